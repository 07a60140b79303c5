# aif scene random --family utrap --seed 11 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0258; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.867, 4.26]
object: [3.869, 1.022]
obstacles:
  - {center: [3.084, 2.145], size: [0.096, 2.546], height: 0.5, yaw_deg: 140.8}
  - {center: [1.608, 1.768], size: [1.81, 0.096], height: 0.5, yaw_deg: 140.8}
  - {center: [3.157, 3.666], size: [1.81, 0.096], height: 0.5, yaw_deg: 140.8}
  - {center: [3.15, 5.594], size: [0.426, 0.812], height: 0.88, yaw_deg: 0.0}
