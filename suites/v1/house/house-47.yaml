# aif scene random --family house --seed 47 --min-gap 0.8 --min-separation 3
# floor covered 0.0469; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.76, height: 9.5, wall_thickness: 0.1, wall_height: 0.5}
home: [9.852, 1.783]
object: [1.652, 1.98]
obstacles:
  - {center: [3.262, 1.991], size: [0.092, 4.062], height: 0.5, yaw_deg: 0.0}
  - {center: [3.262, 7.204], size: [0.092, 4.672], height: 0.5, yaw_deg: 0.0}
  - {center: [7.214, 0.223], size: [0.092, 0.526], height: 0.5, yaw_deg: 0.0}
  - {center: [7.214, 2.767], size: [0.092, 3.034], height: 0.5, yaw_deg: 0.0}
  - {center: [7.214, 6.324], size: [0.092, 2.284], height: 0.5, yaw_deg: 0.0}
  - {center: [7.214, 8.952], size: [0.092, 1.176], height: 0.5, yaw_deg: 0.0}
  - {center: [0.851, 3.177], size: [1.782, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.262, 3.177], size: [1.236, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [6.888, 3.177], size: [4.132, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [10.352, 3.177], size: [0.896, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.457, 6.378], size: [0.994, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.263, 6.378], size: [2.998, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [6.985, 6.378], size: [2.834, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [10.051, 6.378], size: [1.498, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.651, 4.947], size: [1.302, 0.58], height: 0.77, yaw_deg: 0.0}
  - {center: [0.629, 8.031], size: [1.258, 0.5], height: 0.71, yaw_deg: 0.0}
  - {center: [9.169, 7.834], size: [0.552, 1.376], height: 0.71, yaw_deg: 104.2}
