# aif scene random --family utrap --seed 47 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0369; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.557, 2.179]
object: [4.697, 3.615]
obstacles:
  - {center: [3.974, 3.29], size: [0.116, 1.964], height: 0.5, yaw_deg: -163.1}
  - {center: [3.555, 2.197], size: [1.436, 0.116], height: 0.5, yaw_deg: -163.1}
  - {center: [3.018, 3.966], size: [1.436, 0.116], height: 0.5, yaw_deg: -163.1}
  - {center: [5.823, 1.974], size: [0.354, 0.862], height: 0.71, yaw_deg: 0.0}
  - {center: [4.513, 0.557], size: [0.416, 1.114], height: 0.43, yaw_deg: 0.0}
