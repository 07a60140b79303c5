# aif scene random --seed 15 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1203; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.53, 0.672]
object: [1.438, 2.47]
obstacles:
  - {center: [4.615, 3.442], size: [1.204, 0.746], height: 0.62, yaw_deg: 88.2}
  - {center: [2.584, 5.731], size: [1.556, 0.538], height: 0.47, yaw_deg: 0.0}
  - {center: [1.773, 0.254], size: [1.462, 0.508], height: 0.41, yaw_deg: 0.0}
  - {center: [4.491, 5.471], size: [0.656, 1.058], height: 0.79, yaw_deg: 0.0}
  - {center: [5.725, 1.488], size: [0.55, 1.2], height: 0.68, yaw_deg: 0.0}
  - {center: [2.348, 3.15], size: [1.1, 0.444], height: 0.56, yaw_deg: 144.9}
