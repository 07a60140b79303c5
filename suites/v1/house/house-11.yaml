# aif scene random --family house --seed 11 --min-gap 0.8 --min-separation 3
# floor covered 0.0704; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.42, height: 10.3, wall_thickness: 0.1, wall_height: 0.5}
home: [6.211, 7.572]
object: [10.105, 1.852]
obstacles:
  - {center: [2.95, 0.487], size: [0.084, 1.054], height: 0.5, yaw_deg: 0.0}
  - {center: [2.95, 3.158], size: [0.084, 2.672], height: 0.5, yaw_deg: 0.0}
  - {center: [2.95, 7.81], size: [0.084, 5.06], height: 0.5, yaw_deg: 0.0}
  - {center: [5.48, 0.744], size: [0.084, 1.568], height: 0.5, yaw_deg: 0.0}
  - {center: [5.48, 3.31], size: [0.084, 1.896], height: 0.5, yaw_deg: 0.0}
  - {center: [5.48, 6.343], size: [0.084, 2.442], height: 0.5, yaw_deg: 0.0}
  - {center: [5.48, 9.394], size: [0.084, 1.892], height: 0.5, yaw_deg: 0.0}
  - {center: [8.309, 0.505], size: [0.084, 1.09], height: 0.5, yaw_deg: 0.0}
  - {center: [8.309, 3.516], size: [0.084, 3.296], height: 0.5, yaw_deg: 0.0}
  - {center: [8.309, 7.258], size: [0.084, 2.576], height: 0.5, yaw_deg: 0.0}
  - {center: [8.309, 9.884], size: [0.084, 0.912], height: 0.5, yaw_deg: 0.0}
  - {center: [0.539, 3.445], size: [1.158, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [3.903, 3.445], size: [3.862, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [8.246, 3.445], size: [3.22, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [11.072, 3.445], size: [0.776, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [0.443, 6.862], size: [0.966, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [4.012, 6.862], size: [4.252, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [9.257, 6.862], size: [4.406, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [4.242, 1.499], size: [0.444, 0.63], height: 0.58, yaw_deg: 91.1}
  - {center: [6.824, 1.405], size: [0.986, 0.344], height: 0.8, yaw_deg: 117.8}
  - {center: [9.827, 0.251], size: [1.322, 0.502], height: 0.86, yaw_deg: 0.0}
  - {center: [1.729, 5.134], size: [0.994, 0.34], height: 0.76, yaw_deg: 90.0}
  - {center: [0.339, 4.738], size: [0.678, 0.6], height: 0.71, yaw_deg: 0.0}
  - {center: [10.728, 5.25], size: [1.384, 0.474], height: 0.7, yaw_deg: 0.0}
  - {center: [0.259, 8.709], size: [0.518, 1.526], height: 0.65, yaw_deg: 0.0}
  - {center: [6.736, 9.831], size: [0.558, 0.938], height: 0.73, yaw_deg: 0.0}
  - {center: [10.911, 8.774], size: [1.018, 0.588], height: 0.45, yaw_deg: 0.0}
