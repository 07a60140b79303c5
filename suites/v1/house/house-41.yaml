# aif scene random --family house --seed 41 --min-gap 0.8 --min-separation 3
# floor covered 0.1002; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.78, height: 9.32, wall_thickness: 0.1, wall_height: 0.5}
home: [2.357, 5.102]
object: [5.548, 1.182]
obstacles:
  - {center: [3.575, 0.212], size: [0.102, 0.504], height: 0.5, yaw_deg: 0.0}
  - {center: [3.575, 2.523], size: [0.102, 2.378], height: 0.5, yaw_deg: 0.0}
  - {center: [3.575, 6.28], size: [0.102, 3.376], height: 0.5, yaw_deg: 0.0}
  - {center: [3.575, 9.084], size: [0.102, 0.552], height: 0.5, yaw_deg: 0.0}
  - {center: [6.806, 0.25], size: [0.102, 0.58], height: 0.5, yaw_deg: 0.0}
  - {center: [6.806, 2.969], size: [0.102, 2.914], height: 0.5, yaw_deg: 0.0}
  - {center: [6.806, 6.601], size: [0.102, 2.39], height: 0.5, yaw_deg: 0.0}
  - {center: [6.806, 8.987], size: [0.102, 0.746], height: 0.5, yaw_deg: 0.0}
  - {center: [0.744, 2.81], size: [1.568, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.199, 2.81], size: [1.638, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [7.37, 2.81], size: [4.9, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.196, 6.106], size: [0.472, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.132, 6.106], size: [3.664, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [7.846, 6.106], size: [3.948, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.529, 1.276], size: [1.058, 0.374], height: 0.8, yaw_deg: 0.0}
  - {center: [2.347, 0.636], size: [0.652, 1.272], height: 0.43, yaw_deg: 0.0}
  - {center: [5.217, 0.213], size: [1.042, 0.426], height: 0.86, yaw_deg: 0.0}
  - {center: [8.054, 0.346], size: [0.718, 0.692], height: 0.49, yaw_deg: 0.0}
  - {center: [0.573, 4.837], size: [1.146, 0.628], height: 0.76, yaw_deg: 0.0}
  - {center: [5.277, 4.502], size: [0.58, 1.3], height: 0.69, yaw_deg: 12.1}
  - {center: [9.021, 4.604], size: [1.518, 0.558], height: 0.53, yaw_deg: 0.0}
  - {center: [1.779, 7.725], size: [1.196, 0.6], height: 0.83, yaw_deg: 30.7}
  - {center: [5.631, 8.708], size: [0.466, 1.224], height: 0.61, yaw_deg: 0.0}
  - {center: [9.299, 7.629], size: [0.962, 0.456], height: 0.6, yaw_deg: 0.0}
