# aif scene random --family utrap --seed 44 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0375; 12 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.809, 4.141]
object: [1.565, 1.681]
obstacles:
  - {center: [2.443, 2.526], size: [0.136, 2.672], height: 0.5, yaw_deg: 39.1}
  - {center: [2.294, 4.039], size: [1.676, 0.136], height: 0.5, yaw_deg: 39.1}
  - {center: [3.893, 2.071], size: [1.676, 0.136], height: 0.5, yaw_deg: 39.1}
  - {center: [2.557, 5.728], size: [1.018, 0.544], height: 0.67, yaw_deg: 0.0}
