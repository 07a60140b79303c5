# aif scene random --family corridor --seed 24 --min-gap 0.8 --min-separation 3
# floor covered 0.0618; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 8.38, height: 3.528, wall_thickness: 0.1, wall_height: 0.5}
home: [0.645, 1.602]
object: [7.747, 1.578]
obstacles:
  - {center: [0.297, 1.023], size: [0.674, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.116, 1.023], size: [1.316, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [4.228, 1.023], size: [1.232, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [6.16, 1.023], size: [0.996, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [8.03, 1.023], size: [0.78, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [0.165, 2.183], size: [0.41, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.123, 2.183], size: [1.57, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [5.039, 2.183], size: [2.49, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [7.818, 2.183], size: [1.204, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.386, 0.518], size: [0.106, 1.116], height: 0.5, yaw_deg: 0.0}
  - {center: [4.032, 0.518], size: [0.106, 1.116], height: 0.5, yaw_deg: 0.0}
  - {center: [6.138, 0.518], size: [0.106, 1.116], height: 0.5, yaw_deg: 0.0}
  - {center: [2.376, 2.849], size: [0.106, 1.438], height: 0.5, yaw_deg: 0.0}
  - {center: [4.604, 2.849], size: [0.106, 1.438], height: 0.5, yaw_deg: 0.0}
