# aif scene random --family zigzag --seed 8 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0482; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.245, 0.607]
object: [2.101, 5.487]
obstacles:
  - {center: [3.499, 1.384], size: [5.082, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [2.534, 3.04], size: [5.148, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.434, 4.61], size: [5.212, 0.118], height: 0.5, yaw_deg: 0.0}
