# aif scene random --family utrap --seed 13 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0332; 7 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.462, 1.031]
object: [2.814, 4.542]
obstacles:
  - {center: [3.274, 3.687], size: [0.128, 1.922], height: 0.5, yaw_deg: -72.6}
  - {center: [4.381, 3.152], size: [1.684, 0.128], height: 0.5, yaw_deg: -72.6}
  - {center: [2.669, 2.615], size: [1.684, 0.128], height: 0.5, yaw_deg: -72.6}
  - {center: [4.871, 5.423], size: [0.444, 1.154], height: 0.42, yaw_deg: 0.0}
