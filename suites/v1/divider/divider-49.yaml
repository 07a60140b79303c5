# aif scene random --family divider --seed 49 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0606; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.656, 5.23]
object: [0.951, 1.666]
obstacles:
  - {center: [1.902, 2.552], size: [3.884, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [5.413, 2.552], size: [1.254, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [3.1, 0.313], size: [1.0, 0.626], height: 0.57, yaw_deg: 0.0}
  - {center: [5.466, 1.413], size: [1.068, 0.406], height: 0.44, yaw_deg: 0.0}
  - {center: [3.645, 5.552], size: [0.344, 0.896], height: 0.6, yaw_deg: 0.0}
  - {center: [5.488, 4.552], size: [1.024, 0.418], height: 0.7, yaw_deg: 0.0}
