# aif scene random --family utrap --seed 17 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0258; 10 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.123, 2.132]
object: [1.335, 2.421]
obstacles:
  - {center: [2.569, 2.173], size: [0.12, 2.382], height: 0.5, yaw_deg: 5.1}
  - {center: [3.125, 3.358], size: [1.318, 0.12], height: 0.5, yaw_deg: 5.1}
  - {center: [3.326, 1.105], size: [1.318, 0.12], height: 0.5, yaw_deg: 5.1}
  - {center: [0.246, 3.101], size: [0.492, 0.682], height: 0.67, yaw_deg: 0.0}
