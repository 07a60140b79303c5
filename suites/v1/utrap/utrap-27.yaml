# aif scene random --family utrap --seed 27 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0404; 3 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.349, 1.455]
object: [5.063, 3.356]
obstacles:
  - {center: [4.453, 2.858], size: [0.088, 2.326], height: 0.5, yaw_deg: -143.5}
  - {center: [4.425, 1.446], size: [1.724, 0.088], height: 0.5, yaw_deg: -143.5}
  - {center: [3.094, 3.245], size: [1.724, 0.088], height: 0.5, yaw_deg: -143.5}
  - {center: [0.248, 2.485], size: [0.496, 0.754], height: 0.85, yaw_deg: 0.0}
  - {center: [2.158, 0.273], size: [1.06, 0.546], height: 0.53, yaw_deg: 0.0}
