# aif scene random --family house --seed 48 --min-gap 0.8 --min-separation 3
# floor covered 0.0743; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.22, height: 11.2, wall_thickness: 0.1, wall_height: 0.5}
home: [0.754, 5.388]
object: [10.15, 9.606]
obstacles:
  - {center: [2.999, 0.306], size: [0.094, 0.692], height: 0.5, yaw_deg: 0.0}
  - {center: [2.999, 5.553], size: [0.094, 8.046], height: 0.5, yaw_deg: 0.0}
  - {center: [2.999, 10.784], size: [0.094, 0.912], height: 0.5, yaw_deg: 0.0}
  - {center: [5.592, 0.99], size: [0.094, 2.06], height: 0.5, yaw_deg: 0.0}
  - {center: [5.592, 4.115], size: [0.094, 2.382], height: 0.5, yaw_deg: 0.0}
  - {center: [5.592, 7.067], size: [0.094, 1.774], height: 0.5, yaw_deg: 0.0}
  - {center: [5.592, 10.024], size: [0.094, 2.432], height: 0.5, yaw_deg: 0.0}
  - {center: [8.455, 0.678], size: [0.094, 1.436], height: 0.5, yaw_deg: 0.0}
  - {center: [8.455, 6.1], size: [0.094, 7.428], height: 0.5, yaw_deg: 0.0}
  - {center: [8.455, 11.022], size: [0.094, 0.436], height: 0.5, yaw_deg: 0.0}
  - {center: [0.693, 4.024], size: [1.466, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [3.256, 4.024], size: [1.668, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [5.897, 4.024], size: [1.966, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [9.449, 4.024], size: [3.622, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [0.155, 7.105], size: [0.39, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [4.014, 7.105], size: [5.808, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [8.463, 7.105], size: [1.582, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [10.718, 7.105], size: [1.084, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [0.644, 1.557], size: [1.288, 0.456], height: 0.49, yaw_deg: 0.0}
  - {center: [4.292, 0.665], size: [0.552, 1.33], height: 0.72, yaw_deg: 0.0}
  - {center: [4.4, 2.508], size: [0.668, 0.606], height: 0.52, yaw_deg: 83.8}
  - {center: [7.251, 0.593], size: [0.654, 1.186], height: 0.77, yaw_deg: 0.0}
  - {center: [7.005, 2.471], size: [0.7, 0.582], height: 0.55, yaw_deg: 95.9}
  - {center: [10.975, 5.552], size: [0.49, 1.134], height: 0.47, yaw_deg: 0.0}
  - {center: [1.553, 8.841], size: [0.762, 0.566], height: 0.57, yaw_deg: 126.0}
  - {center: [6.809, 9.184], size: [1.416, 0.502], height: 0.81, yaw_deg: 96.9}
  - {center: [9.845, 10.827], size: [0.662, 0.746], height: 0.49, yaw_deg: 0.0}
