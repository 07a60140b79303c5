# aif scene random --family corridor --seed 12 --min-gap 0.8 --min-separation 3
# floor covered 0.0424; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 8.82, height: 3.952, wall_thickness: 0.1, wall_height: 0.5}
home: [0.893, 1.955]
object: [7.893, 1.912]
obstacles:
  - {center: [0.387, 1.273], size: [0.854, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [2.324, 1.273], size: [1.344, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [4.686, 1.273], size: [1.412, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [6.754, 1.273], size: [1.088, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [8.491, 1.273], size: [0.738, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [0.184, 2.649], size: [0.448, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [1.689, 2.649], size: [0.638, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [3.674, 2.649], size: [1.404, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [6.323, 2.649], size: [1.942, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [8.52, 2.649], size: [0.68, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [2.368, 0.638], size: [0.086, 1.356], height: 0.5, yaw_deg: 0.0}
  - {center: [4.247999999999999, 0.638], size: [0.086, 1.356], height: 0.5, yaw_deg: 0.0}
  - {center: [6.574, 0.638], size: [0.086, 1.356], height: 0.5, yaw_deg: 0.0}
  - {center: [1.722, 3.299], size: [0.086, 1.386], height: 0.5, yaw_deg: 0.0}
  - {center: [3.902, 3.299], size: [0.086, 1.386], height: 0.5, yaw_deg: 0.0}
  - {center: [6.2059999999999995, 3.299], size: [0.086, 1.386], height: 0.5, yaw_deg: 0.0}
