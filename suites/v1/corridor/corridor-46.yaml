# aif scene random --family corridor --seed 46 --min-gap 0.8 --min-separation 3
# floor covered 0.0598; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.72, height: 9.28, wall_thickness: 0.1, wall_height: 0.5}
home: [2.024, 8.419]
object: [1.958, 0.888]
obstacles:
  - {center: [1.348, 0.401], size: [0.116, 0.882], height: 0.5, yaw_deg: 0.0}
  - {center: [1.348, 2.18], size: [0.116, 0.888], height: 0.5, yaw_deg: 0.0}
  - {center: [1.348, 3.951], size: [0.116, 0.998], height: 0.5, yaw_deg: 0.0}
  - {center: [1.348, 5.867], size: [0.116, 1.202], height: 0.5, yaw_deg: 0.0}
  - {center: [1.348, 8.363], size: [0.116, 1.914], height: 0.5, yaw_deg: 0.0}
  - {center: [2.612, 0.42], size: [0.116, 0.92], height: 0.5, yaw_deg: 0.0}
  - {center: [2.612, 2.302], size: [0.116, 0.88], height: 0.5, yaw_deg: 0.0}
  - {center: [2.612, 4.338], size: [0.116, 1.224], height: 0.5, yaw_deg: 0.0}
  - {center: [2.612, 6.334], size: [0.116, 0.952], height: 0.5, yaw_deg: 0.0}
  - {center: [2.612, 8.496], size: [0.116, 1.648], height: 0.5, yaw_deg: 0.0}
  - {center: [0.683, 2.2], size: [1.446, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [0.683, 4.09], size: [1.446, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [0.683, 5.88], size: [1.446, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.157, 2.386], size: [1.206, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.157, 4.202], size: [1.206, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.157, 6.295999999999999], size: [1.206, 0.116], height: 0.5, yaw_deg: 0.0}
