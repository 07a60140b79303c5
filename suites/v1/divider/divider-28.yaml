# aif scene random --family divider --seed 28 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0617; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.547, 1.817]
object: [5.379, 3.872]
obstacles:
  - {center: [2.79, 2.273], size: [0.11, 4.626], height: 0.5, yaw_deg: 0.0}
  - {center: [2.79, 5.75], size: [0.11, 0.58], height: 0.5, yaw_deg: 0.0}
  - {center: [0.659, 4.8], size: [1.318, 0.456], height: 0.44, yaw_deg: 0.0}
  - {center: [0.603, 2.687], size: [1.206, 0.466], height: 0.74, yaw_deg: 0.0}
  - {center: [4.384, 0.598], size: [0.472, 1.196], height: 0.71, yaw_deg: 0.0}
