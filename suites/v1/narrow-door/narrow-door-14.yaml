# aif scene random --family narrow-door --seed 14 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0628; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.107, 0.599]
object: [4.493, 3.629]
obstacles:
  - {center: [0.867, 2.932], size: [1.814, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [4.251, 2.932], size: [3.578, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [0.389, 1.2], size: [0.778, 0.572], height: 0.45, yaw_deg: 0.0}
  - {center: [0.304, 4.354], size: [0.608, 1.08], height: 0.51, yaw_deg: 0.0}
  - {center: [2.883, 5.743], size: [1.234, 0.514], height: 0.66, yaw_deg: 0.0}
