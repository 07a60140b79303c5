# aif scene random --seed 35 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1211; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.84, 2.026]
object: [5.028, 5.012]
obstacles:
  - {center: [3.162, 1.876], size: [1.58, 0.63], height: 0.62, yaw_deg: 6.3}
  - {center: [0.347, 4.141], size: [0.694, 1.426], height: 0.82, yaw_deg: 0.0}
  - {center: [1.967, 0.269], size: [1.546, 0.538], height: 0.42, yaw_deg: 0.0}
  - {center: [5.473, 1.599], size: [1.054, 0.706], height: 0.57, yaw_deg: 0.0}
  - {center: [2.884, 5.495], size: [0.404, 1.01], height: 0.87, yaw_deg: 0.0}
  - {center: [4.158, 4.178], size: [0.638, 0.552], height: 0.45, yaw_deg: 19.9}
