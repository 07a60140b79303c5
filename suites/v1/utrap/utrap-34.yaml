# aif scene random --family utrap --seed 34 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0350; 8 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.578, 4.4]
object: [4.604, 2.497]
obstacles:
  - {center: [3.596, 2.719], size: [0.092, 1.972], height: 0.5, yaw_deg: 142.7}
  - {center: [2.497, 2.375], size: [1.332, 0.092], height: 0.5, yaw_deg: 142.7}
  - {center: [3.636, 3.871], size: [1.332, 0.092], height: 0.5, yaw_deg: 142.7}
  - {center: [1.409, 0.22], size: [1.134, 0.44], height: 0.63, yaw_deg: 0.0}
  - {center: [3.435, 5.615], size: [0.446, 0.77], height: 0.57, yaw_deg: 0.0}
