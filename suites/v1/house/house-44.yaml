# aif scene random --family house --seed 44 --min-gap 0.8 --min-separation 3
# floor covered 0.0896; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.6, height: 10.22, wall_thickness: 0.1, wall_height: 0.5}
home: [0.501, 1.332]
object: [4.883, 8.692]
obstacles:
  - {center: [3.103, 0.21], size: [0.118, 0.5], height: 0.5, yaw_deg: 0.0}
  - {center: [3.103, 2.823], size: [0.118, 2.866], height: 0.5, yaw_deg: 0.0}
  - {center: [3.103, 6.48], size: [0.118, 2.74], height: 0.5, yaw_deg: 0.0}
  - {center: [3.103, 9.49], size: [0.118, 1.54], height: 0.5, yaw_deg: 0.0}
  - {center: [6.11, 0.499], size: [0.118, 1.078], height: 0.5, yaw_deg: 0.0}
  - {center: [6.11, 3.521], size: [0.118, 3.062], height: 0.5, yaw_deg: 0.0}
  - {center: [6.11, 7.364], size: [0.118, 2.912], height: 0.5, yaw_deg: 0.0}
  - {center: [6.11, 10.013], size: [0.118, 0.494], height: 0.5, yaw_deg: 0.0}
  - {center: [0.611, 3.381], size: [1.302, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.249, 3.381], size: [2.346, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [6.297, 3.381], size: [1.766, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [8.867, 3.381], size: [1.546, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.444, 6.928], size: [6.968, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [8.681, 6.928], size: [1.918, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [1.605, 1.719], size: [1.164, 0.754], height: 0.54, yaw_deg: 109.6}
  - {center: [4.471, 1.472], size: [1.094, 0.44], height: 0.61, yaw_deg: 122.4}
  - {center: [8.192, 1.98], size: [0.64, 0.762], height: 0.72, yaw_deg: 19.7}
  - {center: [8.027, 0.225], size: [1.15, 0.45], height: 0.6, yaw_deg: 0.0}
  - {center: [1.159, 5.441], size: [0.7, 0.576], height: 0.42, yaw_deg: 94.5}
  - {center: [8.945, 5.162], size: [1.31, 0.5], height: 0.66, yaw_deg: 0.0}
  - {center: [1.366, 8.46], size: [0.854, 0.36], height: 0.79, yaw_deg: 66.7}
  - {center: [4.707, 9.936], size: [0.736, 0.568], height: 0.86, yaw_deg: 0.0}
  - {center: [9.338, 8.709], size: [0.524, 1.064], height: 0.67, yaw_deg: 0.0}
  - {center: [7.554, 9.603], size: [0.474, 1.234], height: 0.52, yaw_deg: 0.0}
