# aif scene random --seed 14 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1197; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.069, 4.574]
object: [4.107, 0.763]
obstacles:
  - {center: [1.288, 0.817], size: [0.642, 1.634], height: 0.89, yaw_deg: 0.0}
  - {center: [4.625, 3.597], size: [1.548, 0.666], height: 0.53, yaw_deg: 105.8}
  - {center: [1.118, 5.326], size: [0.558, 1.348], height: 0.59, yaw_deg: 0.0}
  - {center: [2.982, 2.149], size: [0.92, 0.596], height: 0.77, yaw_deg: 25.9}
  - {center: [4.08, 5.79], size: [1.138, 0.42], height: 0.74, yaw_deg: 0.0}
  - {center: [1.299, 3.089], size: [0.846, 0.544], height: 0.67, yaw_deg: 82.7}
