# aif scene random --family utrap --seed 32 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0369; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.748, 2.043]
object: [5.001, 3.13]
obstacles:
  - {center: [4.219, 3.146], size: [0.084, 2.548], height: 0.5, yaw_deg: -164.5}
  - {center: [3.803, 1.752], size: [1.546, 0.084], height: 0.5, yaw_deg: -164.5}
  - {center: [3.145, 4.127], size: [1.546, 0.084], height: 0.5, yaw_deg: -164.5}
  - {center: [1.358, 3.152], size: [0.774, 0.536], height: 0.59, yaw_deg: 167.5}
  - {center: [4.897, 5.598], size: [0.552, 0.804], height: 0.57, yaw_deg: 0.0}
