# aif scene random --family utrap --seed 3 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0334; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.585, 3.934]
object: [4.219, 3.999]
obstacles:
  - {center: [2.956, 4.112], size: [0.104, 1.998], height: 0.5, yaw_deg: -172.6}
  - {center: [2.406, 3.085], size: [1.356, 0.104], height: 0.5, yaw_deg: -172.6}
  - {center: [2.162, 4.963], size: [1.356, 0.104], height: 0.5, yaw_deg: -172.6}
  - {center: [5.531, 4.545], size: [0.938, 0.424], height: 0.45, yaw_deg: 0.0}
  - {center: [3.763, 2.027], size: [0.694, 0.474], height: 0.71, yaw_deg: 165.5}
