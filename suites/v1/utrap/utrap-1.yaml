# aif scene random --family utrap --seed 1 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0304; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.253, 4.359]
object: [3.771, 1.205]
obstacles:
  - {center: [3.551, 2.166], size: [0.116, 1.96], height: 0.5, yaw_deg: 123.8}
  - {center: [2.429, 2.184], size: [1.278, 0.116], height: 0.5, yaw_deg: 123.8}
  - {center: [3.961, 3.21], size: [1.278, 0.116], height: 0.5, yaw_deg: 123.8}
  - {center: [0.429, 4.079], size: [0.858, 0.352], height: 0.71, yaw_deg: 0.0}
  - {center: [1.708, 5.572], size: [0.316, 0.856], height: 0.59, yaw_deg: 0.0}
