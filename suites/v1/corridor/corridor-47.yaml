# aif scene random --family corridor --seed 47 --min-gap 0.8 --min-separation 3
# floor covered 0.0581; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.18, height: 3.208, wall_thickness: 0.1, wall_height: 0.5}
home: [8.599, 1.626]
object: [0.541, 1.662]
obstacles:
  - {center: [0.161, 1.071], size: [0.402, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.034, 1.071], size: [1.652, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [4.252, 1.071], size: [0.896, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [6.773, 1.071], size: [2.382, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [9.054, 1.071], size: [0.332, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.194, 2.239], size: [0.468, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [1.807, 2.239], size: [0.922, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.765, 2.239], size: [1.158, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [5.96, 2.239], size: [1.544, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [8.414, 2.239], size: [1.612, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.056, 0.541], size: [0.102, 1.162], height: 0.5, yaw_deg: 0.0}
  - {center: [4.388, 0.541], size: [0.102, 1.162], height: 0.5, yaw_deg: 0.0}
  - {center: [6.026, 0.541], size: [0.102, 1.162], height: 0.5, yaw_deg: 0.0}
  - {center: [1.796, 2.718], size: [0.102, 1.06], height: 0.5, yaw_deg: 0.0}
  - {center: [3.6719999999999997, 2.718], size: [0.102, 1.06], height: 0.5, yaw_deg: 0.0}
  - {center: [5.914, 2.718], size: [0.102, 1.06], height: 0.5, yaw_deg: 0.0}
