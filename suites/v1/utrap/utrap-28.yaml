# aif scene random --family utrap --seed 28 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0424; 11 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.53, 3.912]
object: [1.08, 2.45]
obstacles:
  - {center: [2.335, 2.729], size: [0.104, 2.04], height: 0.5, yaw_deg: 22.7}
  - {center: [2.61, 3.894], size: [1.408, 0.104], height: 0.5, yaw_deg: 22.7}
  - {center: [3.358, 2.108], size: [1.408, 0.104], height: 0.5, yaw_deg: 22.7}
  - {center: [1.805, 0.338], size: [0.858, 0.676], height: 0.55, yaw_deg: 0.0}
  - {center: [0.284, 1.274], size: [0.568, 0.798], height: 0.58, yaw_deg: 0.0}
