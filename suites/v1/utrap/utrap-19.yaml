# aif scene random --family utrap --seed 19 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0308; 11 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.768, 1.301]
object: [0.566, 3.814]
obstacles:
  - {center: [1.871, 3.32], size: [0.128, 2.588], height: 0.5, yaw_deg: -41.7}
  - {center: [3.301, 3.693], size: [1.64, 0.128], height: 0.5, yaw_deg: -41.7}
  - {center: [1.665, 1.856], size: [1.64, 0.128], height: 0.5, yaw_deg: -41.7}
  - {center: [3.255, 5.529], size: [0.4, 0.942], height: 0.68, yaw_deg: 0.0}
