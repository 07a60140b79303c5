# aif scene random --family zigzag --seed 16 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0227; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.471, 5.057]
object: [1.064, 0.714]
obstacles:
  - {center: [3.446, 1.983], size: [5.188, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.523, 3.976], size: [5.126, 0.088], height: 0.5, yaw_deg: 0.0}
