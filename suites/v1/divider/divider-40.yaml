# aif scene random --family divider --seed 40 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0369; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.621, 3.208]
object: [4.571, 3.974]
obstacles:
  - {center: [3.379, 0.636], size: [0.118, 1.352], height: 0.5, yaw_deg: 0.0}
  - {center: [3.379, 4.165], size: [0.118, 3.75], height: 0.5, yaw_deg: 0.0}
  - {center: [1.744, 1.665], size: [0.36, 1.072], height: 0.57, yaw_deg: 31.8}
  - {center: [4.573, 0.47], size: [0.366, 0.94], height: 0.61, yaw_deg: 0.0}
