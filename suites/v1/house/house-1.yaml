# aif scene random --family house --seed 1 --min-gap 0.8 --min-separation 3
# floor covered 0.0594; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.6, height: 11.36, wall_thickness: 0.1, wall_height: 0.5}
home: [1.511, 10.476]
object: [10.618, 7.245]
obstacles:
  - {center: [2.662, 2.67], size: [0.116, 5.42], height: 0.5, yaw_deg: 0.0}
  - {center: [2.662, 7.288], size: [0.116, 1.968], height: 0.5, yaw_deg: 0.0}
  - {center: [2.662, 10.251], size: [0.116, 2.298], height: 0.5, yaw_deg: 0.0}
  - {center: [6.049, 0.311], size: [0.116, 0.702], height: 0.5, yaw_deg: 0.0}
  - {center: [6.049, 3.623], size: [0.116, 4.138], height: 0.5, yaw_deg: 0.0}
  - {center: [6.049, 8.936], size: [0.116, 4.928], height: 0.5, yaw_deg: 0.0}
  - {center: [8.589, 0.445], size: [0.116, 0.97], height: 0.5, yaw_deg: 0.0}
  - {center: [8.589, 4.133], size: [0.116, 4.746], height: 0.5, yaw_deg: 0.0}
  - {center: [8.589, 8.39], size: [0.116, 2.04], height: 0.5, yaw_deg: 0.0}
  - {center: [8.589, 10.837], size: [0.116, 1.126], height: 0.5, yaw_deg: 0.0}
  - {center: [0.592, 3.615], size: [1.264, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.173, 3.615], size: [2.034, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [5.711, 3.615], size: [1.426, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [8.713, 3.615], size: [2.718, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [11.353, 3.615], size: [0.574, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [1.635, 7.875], size: [3.35, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [5.671, 7.875], size: [2.866, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [9.857, 7.875], size: [3.566, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [10.389, 0.486], size: [0.666, 0.972], height: 0.77, yaw_deg: 0.0}
  - {center: [1.284, 5.164], size: [0.936, 0.38], height: 0.62, yaw_deg: 47.9}
  - {center: [4.363, 5.629], size: [0.964, 0.386], height: 0.44, yaw_deg: 8.2}
  - {center: [0.658, 9.402], size: [1.316, 0.63], height: 0.68, yaw_deg: 0.0}
  - {center: [10.948, 10.108], size: [1.304, 0.438], height: 0.62, yaw_deg: 0.0}
