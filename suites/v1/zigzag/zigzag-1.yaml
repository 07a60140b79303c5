# aif scene random --family zigzag --seed 1 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0228; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.383, 2.641]
object: [4.74, 4.092]
obstacles:
  - {center: [2.015, 3.464], size: [0.082, 5.152], height: 0.5, yaw_deg: 0.0}
  - {center: [4.066, 2.546], size: [0.082, 5.172], height: 0.5, yaw_deg: 0.0}
