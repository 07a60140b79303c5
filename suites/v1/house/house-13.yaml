# aif scene random --family house --seed 13 --min-gap 0.8 --min-separation 3
# floor covered 0.0787; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.88, height: 9.36, wall_thickness: 0.1, wall_height: 0.5}
home: [0.569, 7.462]
object: [5.318, 1.724]
obstacles:
  - {center: [3.256, 0.864], size: [0.104, 1.808], height: 0.5, yaw_deg: 0.0}
  - {center: [3.256, 3.74], size: [0.104, 2.104], height: 0.5, yaw_deg: 0.0}
  - {center: [3.256, 6.421], size: [0.104, 1.514], height: 0.5, yaw_deg: 0.0}
  - {center: [3.256, 8.75], size: [0.104, 1.3], height: 0.5, yaw_deg: 0.0}
  - {center: [6.302, 1.973], size: [0.104, 4.026], height: 0.5, yaw_deg: 0.0}
  - {center: [6.302, 7.171], size: [0.104, 4.458], height: 0.5, yaw_deg: 0.0}
  - {center: [0.984, 3.184], size: [2.048, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [3.879, 3.184], size: [2.094, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [6.695, 3.184], size: [1.846, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [9.247, 3.184], size: [1.346, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [0.585, 6.131], size: [1.25, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [3.138, 6.131], size: [2.292, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [6.166, 6.131], size: [2.092, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [9.065, 6.131], size: [1.71, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [1.724, 0.576], size: [0.648, 1.152], height: 0.67, yaw_deg: 0.0}
  - {center: [0.192, 1.454], size: [0.384, 1.052], height: 0.86, yaw_deg: 0.0}
  - {center: [4.938, 0.39], size: [0.534, 0.78], height: 0.68, yaw_deg: 0.0}
  - {center: [1.592, 4.677], size: [0.604, 0.61], height: 0.45, yaw_deg: 118.8}
  - {center: [4.607, 4.831], size: [0.886, 0.436], height: 0.74, yaw_deg: 106.9}
  - {center: [9.529, 4.628], size: [0.702, 0.562], height: 0.76, yaw_deg: 0.0}
  - {center: [2.017, 8.814], size: [0.58, 1.092], height: 0.49, yaw_deg: 0.0}
  - {center: [5.001, 7.604], size: [0.642, 0.516], height: 0.52, yaw_deg: 30.6}
  - {center: [8.751, 8.731], size: [0.436, 1.258], height: 0.57, yaw_deg: 0.0}
