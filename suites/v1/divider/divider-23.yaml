# aif scene random --family divider --seed 23 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0621; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.641, 5.049]
object: [5.079, 2.21]
obstacles:
  - {center: [3.364, 0.744], size: [0.11, 1.568], height: 0.5, yaw_deg: 0.0}
  - {center: [3.364, 4.258], size: [0.11, 3.564], height: 0.5, yaw_deg: 0.0}
  - {center: [0.205, 3.94], size: [0.41, 0.846], height: 0.74, yaw_deg: 0.0}
  - {center: [0.405, 1.552], size: [0.81, 0.32], height: 0.75, yaw_deg: 0.0}
  - {center: [5.451, 3.443], size: [1.098, 0.636], height: 0.67, yaw_deg: 0.0}
  - {center: [4.845, 5.571], size: [0.372, 0.858], height: 0.73, yaw_deg: 0.0}
