# aif scene random --family house --seed 4 --min-gap 0.8 --min-separation 3
# floor covered 0.0843; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.12, height: 9.1, wall_thickness: 0.1, wall_height: 0.5}
home: [4.422, 1.937]
object: [0.505, 4.928]
obstacles:
  - {center: [3.142, 0.253], size: [0.112, 0.586], height: 0.5, yaw_deg: 0.0}
  - {center: [3.142, 4.022], size: [0.112, 5.204], height: 0.5, yaw_deg: 0.0}
  - {center: [3.142, 8.373], size: [0.112, 1.534], height: 0.5, yaw_deg: 0.0}
  - {center: [5.784, 0.394], size: [0.112, 0.868], height: 0.5, yaw_deg: 0.0}
  - {center: [5.784, 2.571], size: [0.112, 1.586], height: 0.5, yaw_deg: 0.0}
  - {center: [5.784, 5.765], size: [0.112, 2.942], height: 0.5, yaw_deg: 0.0}
  - {center: [5.784, 8.617], size: [0.112, 1.046], height: 0.5, yaw_deg: 0.0}
  - {center: [0.307, 2.99], size: [0.694, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [3.083, 2.99], size: [2.922, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [7.256, 2.99], size: [3.808, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [0.252, 6.069], size: [0.584, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [2.976, 6.069], size: [2.888, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [6.422, 6.069], size: [2.412, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [8.805, 6.069], size: [0.71, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [1.558, 0.28], size: [1.116, 0.56], height: 0.45, yaw_deg: 0.0}
  - {center: [4.667, 0.384], size: [0.346, 0.768], height: 0.77, yaw_deg: 0.0}
  - {center: [7.798, 0.657], size: [0.548, 1.314], height: 0.59, yaw_deg: 0.0}
  - {center: [1.479, 4.467], size: [0.386, 1.084], height: 0.79, yaw_deg: 123.7}
  - {center: [4.478, 4.424], size: [0.798, 0.414], height: 0.68, yaw_deg: 142.8}
  - {center: [1.286, 8.553], size: [0.564, 1.094], height: 0.56, yaw_deg: 0.0}
  - {center: [4.38, 8.654], size: [0.526, 0.892], height: 0.79, yaw_deg: 0.0}
  - {center: [8.524, 7.173], size: [1.192, 0.482], height: 0.73, yaw_deg: 0.0}
