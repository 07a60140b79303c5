# aif scene random --family house --seed 15 --min-gap 0.8 --min-separation 3
# floor covered 0.0727; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.42, height: 9.1, wall_thickness: 0.1, wall_height: 0.5}
home: [8.732, 4.286]
object: [2.465, 3.99]
obstacles:
  - {center: [3.569, 0.706], size: [0.094, 1.492], height: 0.5, yaw_deg: 0.0}
  - {center: [3.569, 3.076], size: [0.094, 1.676], height: 0.5, yaw_deg: 0.0}
  - {center: [3.569, 5.882], size: [0.094, 2.052], height: 0.5, yaw_deg: 0.0}
  - {center: [3.569, 8.453], size: [0.094, 1.374], height: 0.5, yaw_deg: 0.0}
  - {center: [7.533, 0.333], size: [0.094, 0.746], height: 0.5, yaw_deg: 0.0}
  - {center: [7.533, 4.308], size: [0.094, 5.696], height: 0.5, yaw_deg: 0.0}
  - {center: [7.533, 8.627], size: [0.094, 1.026], height: 0.5, yaw_deg: 0.0}
  - {center: [0.766, 3.197], size: [1.612, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [4.364, 3.197], size: [3.66, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [8.513, 3.197], size: [2.934, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [11.121, 3.197], size: [0.678, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [1.058, 6.066], size: [2.196, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [3.784, 6.066], size: [1.732, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [8.509, 6.066], size: [5.902, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [1.863, 0.234], size: [1.364, 0.468], height: 0.67, yaw_deg: 0.0}
  - {center: [0.306, 4.583], size: [0.612, 0.644], height: 0.86, yaw_deg: 0.0}
  - {center: [5.362, 4.546], size: [0.514, 0.88], height: 0.83, yaw_deg: 73.6}
  - {center: [10.989, 4.478], size: [0.862, 0.616], height: 0.89, yaw_deg: 0.0}
  - {center: [0.579, 7.731], size: [1.158, 0.502], height: 0.73, yaw_deg: 0.0}
  - {center: [2.267, 8.533], size: [0.558, 1.134], height: 0.53, yaw_deg: 0.0}
  - {center: [6.169, 7.507], size: [0.382, 1.066], height: 0.56, yaw_deg: 144.2}
  - {center: [4.84, 8.705], size: [0.486, 0.79], height: 0.66, yaw_deg: 0.0}
  - {center: [9.8, 8.533], size: [0.432, 1.134], height: 0.43, yaw_deg: 0.0}
