# aif scene random --family utrap --seed 50 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0413; 15 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.859, 2.946]
object: [4.431, 3.653]
obstacles:
  - {center: [3.473, 3.331], size: [0.12, 2.226], height: 0.5, yaw_deg: -162.0}
  - {center: [2.968, 2.06], size: [1.746, 0.12], height: 0.5, yaw_deg: -162.0}
  - {center: [2.317, 4.063], size: [1.746, 0.12], height: 0.5, yaw_deg: -162.0}
  - {center: [5.796, 1.827], size: [0.408, 1.096], height: 0.63, yaw_deg: 0.0}
  - {center: [0.415, 4.829], size: [0.83, 0.472], height: 0.79, yaw_deg: 0.0}
