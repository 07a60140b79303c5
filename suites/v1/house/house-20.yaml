# aif scene random --family house --seed 20 --min-gap 0.8 --min-separation 3
# floor covered 0.0849; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.72, height: 11.64, wall_thickness: 0.1, wall_height: 0.5}
home: [10.848, 4.817]
object: [2.335, 9.701]
obstacles:
  - {center: [4.188, 0.279], size: [0.116, 0.638], height: 0.5, yaw_deg: 0.0}
  - {center: [4.188, 2.694], size: [0.116, 2.56], height: 0.5, yaw_deg: 0.0}
  - {center: [4.188, 6.084], size: [0.116, 2.472], height: 0.5, yaw_deg: 0.0}
  - {center: [4.188, 8.925], size: [0.116, 1.69], height: 0.5, yaw_deg: 0.0}
  - {center: [4.188, 11.214], size: [0.116, 0.932], height: 0.5, yaw_deg: 0.0}
  - {center: [7.885, 1.701], size: [0.116, 3.482], height: 0.5, yaw_deg: 0.0}
  - {center: [7.885, 5.126], size: [0.116, 1.868], height: 0.5, yaw_deg: 0.0}
  - {center: [7.885, 9.366], size: [0.116, 4.628], height: 0.5, yaw_deg: 0.0}
  - {center: [1.194, 2.623], size: [2.468, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [5.976, 2.623], size: [5.156, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [10.54, 2.623], size: [2.44, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [0.981, 5.554], size: [2.042, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [4.762, 5.554], size: [3.748, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [7.861, 5.554], size: [0.886, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [10.515, 5.554], size: [2.49, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [2.497, 8.624], size: [5.074, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [7.377, 8.624], size: [3.074, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [10.767, 8.624], size: [1.986, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [6.222, 0.425], size: [1.004, 0.85], height: 0.53, yaw_deg: 0.0}
  - {center: [1.651, 4.137], size: [0.784, 0.632], height: 0.9, yaw_deg: 78.5}
  - {center: [6.244, 4.071], size: [0.75, 0.7], height: 0.68, yaw_deg: 4.4}
  - {center: [9.931, 4.051], size: [0.752, 0.692], height: 0.62, yaw_deg: 146.5}
  - {center: [0.537, 7.274], size: [1.074, 0.728], height: 0.49, yaw_deg: 0.0}
  - {center: [6.26, 7.194], size: [0.872, 0.752], height: 0.74, yaw_deg: 5.4}
  - {center: [9.65, 7.14], size: [0.892, 0.51], height: 0.45, yaw_deg: 129.6}
  - {center: [1.93, 11.089], size: [0.412, 1.102], height: 0.52, yaw_deg: 0.0}
  - {center: [0.356, 10.154], size: [0.712, 1.186], height: 0.67, yaw_deg: 0.0}
  - {center: [5.63, 10.239], size: [0.43, 0.898], height: 0.46, yaw_deg: 8.2}
