# aif scene random --family zigzag --seed 20 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0483; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.576, 1.729]
object: [5.401, 0.71]
obstacles:
  - {center: [1.622, 2.494], size: [0.108, 5.068], height: 0.5, yaw_deg: 0.0}
  - {center: [3.027, 3.421], size: [0.108, 5.238], height: 0.5, yaw_deg: 0.0}
  - {center: [4.363, 2.548], size: [0.108, 5.176], height: 0.5, yaw_deg: 0.0}
