# aif scene random --seed 45 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1210; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.985, 2.7]
object: [1.598, 1.25]
obstacles:
  - {center: [3.683, 0.683], size: [0.672, 1.366], height: 0.75, yaw_deg: 0.0}
  - {center: [2.128, 5.674], size: [1.316, 0.652], height: 0.6, yaw_deg: 0.0}
  - {center: [5.573, 1.277], size: [0.854, 0.94], height: 0.62, yaw_deg: 0.0}
  - {center: [3.588, 4.119], size: [1.356, 0.544], height: 0.88, yaw_deg: 61.0}
  - {center: [0.594, 2.131], size: [1.188, 0.442], height: 0.83, yaw_deg: 0.0}
  - {center: [5.691, 3.702], size: [0.618, 0.776], height: 0.79, yaw_deg: 0.0}
