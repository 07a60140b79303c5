# aif scene random --family divider --seed 32 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0593; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.859, 2.134]
object: [0.558, 4.9]
obstacles:
  - {center: [1.5, 3.009], size: [3.08, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [4.944, 3.009], size: [2.192, 0.12], height: 0.5, yaw_deg: 0.0}
  - {center: [1.358, 1.549], size: [0.818, 0.564], height: 0.59, yaw_deg: 167.5}
  - {center: [5.707, 1.29], size: [0.586, 0.852], height: 0.57, yaw_deg: 0.0}
  - {center: [2.912, 5.732], size: [1.004, 0.536], height: 0.77, yaw_deg: 0.0}
