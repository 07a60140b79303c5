# aif scene random --family corridor --seed 38 --min-gap 0.8 --min-separation 3
# floor covered 0.0628; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.98, height: 3.192, wall_thickness: 0.1, wall_height: 0.5}
home: [9.095, 1.575]
object: [0.516, 1.623]
obstacles:
  - {center: [0.122, 1.019], size: [0.324, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [1.908, 1.019], size: [1.308, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [4.032, 1.019], size: [1.328, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [6.0, 1.019], size: [0.76, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [7.979, 1.019], size: [1.454, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [9.819, 1.019], size: [0.402, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [0.334, 2.203], size: [0.748, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [2.153, 2.203], size: [0.966, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [4.068, 2.203], size: [1.148, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [6.325, 2.203], size: [1.558, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [9.06, 2.203], size: [1.92, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [1.654, 0.517], size: [0.11, 1.114], height: 0.5, yaw_deg: 0.0}
  - {center: [3.7199999999999998, 0.517], size: [0.11, 1.114], height: 0.5, yaw_deg: 0.0}
  - {center: [5.8919999999999995, 0.517], size: [0.11, 1.114], height: 0.5, yaw_deg: 0.0}
  - {center: [7.571999999999999, 0.517], size: [0.11, 1.114], height: 0.5, yaw_deg: 0.0}
  - {center: [1.982, 2.69], size: [0.11, 1.084], height: 0.5, yaw_deg: 0.0}
  - {center: [4.244, 2.69], size: [0.11, 1.084], height: 0.5, yaw_deg: 0.0}
  - {center: [6.608, 2.69], size: [0.11, 1.084], height: 0.5, yaw_deg: 0.0}
