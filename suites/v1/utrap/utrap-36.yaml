# aif scene random --family utrap --seed 36 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0269; 5 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.252, 2.125]
object: [1.583, 4.897]
obstacles:
  - {center: [2.449, 4.236], size: [0.116, 1.846], height: 0.5, yaw_deg: -52.3}
  - {center: [3.628, 4.125], size: [1.618, 0.116], height: 0.5, yaw_deg: -52.3}
  - {center: [2.259, 3.067], size: [1.618, 0.116], height: 0.5, yaw_deg: -52.3}
  - {center: [0.491, 1.533], size: [0.982, 0.404], height: 0.76, yaw_deg: 0.0}
