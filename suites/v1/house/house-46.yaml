# aif scene random --family house --seed 46 --min-gap 0.8 --min-separation 3
# floor covered 0.0828; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.92, height: 10.1, wall_thickness: 0.1, wall_height: 0.5}
home: [1.466, 2.248]
object: [0.916, 7.588]
obstacles:
  - {center: [3.549, 0.727], size: [0.12, 1.534], height: 0.5, yaw_deg: 0.0}
  - {center: [3.549, 3.771], size: [0.12, 2.758], height: 0.5, yaw_deg: 0.0}
  - {center: [3.549, 7.205], size: [0.12, 2.222], height: 0.5, yaw_deg: 0.0}
  - {center: [3.549, 9.716], size: [0.12, 0.848], height: 0.5, yaw_deg: 0.0}
  - {center: [7.586, 0.424], size: [0.12, 0.928], height: 0.5, yaw_deg: 0.0}
  - {center: [7.586, 2.842], size: [0.12, 2.268], height: 0.5, yaw_deg: 0.0}
  - {center: [7.586, 6.792], size: [0.12, 3.64], height: 0.5, yaw_deg: 0.0}
  - {center: [7.586, 9.783], size: [0.12, 0.714], height: 0.5, yaw_deg: 0.0}
  - {center: [0.32, 3.036], size: [0.72, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [3.334, 3.036], size: [3.652, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [8.512, 3.036], size: [4.896, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [2.299, 6.902], size: [4.678, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [7.413, 6.902], size: [3.59, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [10.527, 6.902], size: [0.866, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [1.45, 0.172], size: [0.974, 0.344], height: 0.43, yaw_deg: 0.0}
  - {center: [2.049, 1.52], size: [0.802, 0.32], height: 0.52, yaw_deg: 35.7}
  - {center: [5.905, 0.411], size: [0.778, 0.822], height: 0.54, yaw_deg: 0.0}
  - {center: [9.156, 0.423], size: [0.966, 0.846], height: 0.75, yaw_deg: 0.0}
  - {center: [1.893, 5.471], size: [0.418, 0.934], height: 0.49, yaw_deg: 110.7}
  - {center: [9.571, 4.76], size: [0.418, 0.798], height: 0.88, yaw_deg: 30.6}
  - {center: [0.471, 8.907], size: [0.942, 0.362], height: 0.64, yaw_deg: 0.0}
  - {center: [2.489, 9.583], size: [0.39, 1.034], height: 0.57, yaw_deg: 0.0}
  - {center: [6.15, 9.607], size: [0.636, 0.986], height: 0.78, yaw_deg: 0.0}
  - {center: [5.01, 8.285], size: [0.334, 0.96], height: 0.56, yaw_deg: 47.2}
  - {center: [9.507, 9.579], size: [0.768, 1.042], height: 0.59, yaw_deg: 0.0}
