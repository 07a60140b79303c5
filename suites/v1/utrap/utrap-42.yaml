# aif scene random --family utrap --seed 42 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0436; 6 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.322, 1.29]
object: [3.418, 5.131]
obstacles:
  - {center: [3.609, 3.985], size: [0.132, 2.552], height: 0.5, yaw_deg: -84.0}
  - {center: [4.893, 3.341], size: [1.548, 0.132], height: 0.5, yaw_deg: -84.0}
  - {center: [2.486, 3.088], size: [1.548, 0.132], height: 0.5, yaw_deg: -84.0}
  - {center: [2.403, 0.159], size: [0.93, 0.318], height: 0.48, yaw_deg: 0.0}
  - {center: [4.451, 5.615], size: [0.702, 0.77], height: 0.63, yaw_deg: 0.0}
