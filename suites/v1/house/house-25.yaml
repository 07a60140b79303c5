# aif scene random --family house --seed 25 --min-gap 0.8 --min-separation 3
# floor covered 0.0831; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.02, height: 9.36, wall_thickness: 0.1, wall_height: 0.5}
home: [0.525, 2.067]
object: [8.392, 7.586]
obstacles:
  - {center: [2.817, 0.27], size: [0.102, 0.62], height: 0.5, yaw_deg: 0.0}
  - {center: [2.817, 2.702], size: [0.102, 2.544], height: 0.5, yaw_deg: 0.0}
  - {center: [2.817, 6.53], size: [0.102, 3.16], height: 0.5, yaw_deg: 0.0}
  - {center: [2.817, 9.172], size: [0.102, 0.456], height: 0.5, yaw_deg: 0.0}
  - {center: [5.931, 0.252], size: [0.102, 0.584], height: 0.5, yaw_deg: 0.0}
  - {center: [5.931, 2.764], size: [0.102, 2.844], height: 0.5, yaw_deg: 0.0}
  - {center: [5.931, 5.94], size: [0.102, 1.716], height: 0.5, yaw_deg: 0.0}
  - {center: [5.931, 8.511], size: [0.102, 1.778], height: 0.5, yaw_deg: 0.0}
  - {center: [0.77, 3.037], size: [1.62, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.316, 3.037], size: [1.86, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [7.123, 3.037], size: [3.874, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.52, 6.01], size: [1.12, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.956, 6.01], size: [2.06, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [7.009, 6.01], size: [4.102, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [1.746, 0.53], size: [0.438, 1.06], height: 0.78, yaw_deg: 0.0}
  - {center: [4.585, 0.658], size: [0.6, 1.316], height: 0.83, yaw_deg: 0.0}
  - {center: [0.665, 4.345], size: [1.33, 0.476], height: 0.72, yaw_deg: 0.0}
  - {center: [4.293, 4.597], size: [0.538, 0.97], height: 0.42, yaw_deg: 130.1}
  - {center: [8.746, 4.56], size: [0.548, 1.102], height: 0.66, yaw_deg: 0.0}
  - {center: [0.542, 7.825], size: [1.084, 0.812], height: 0.51, yaw_deg: 0.0}
  - {center: [4.071, 8.859], size: [0.336, 1.002], height: 0.64, yaw_deg: 0.0}
