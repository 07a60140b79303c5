# aif scene random --seed 40 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1199; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.365, 2.243]
object: [4.974, 5.294]
obstacles:
  - {center: [3.649, 4.214], size: [0.75, 1.358], height: 0.75, yaw_deg: 131.5}
  - {center: [0.728, 2.925], size: [1.456, 0.662], height: 0.79, yaw_deg: 0.0}
  - {center: [2.643, 0.617], size: [0.618, 1.234], height: 0.71, yaw_deg: 0.0}
  - {center: [1.92, 5.556], size: [0.728, 0.888], height: 0.81, yaw_deg: 0.0}
  - {center: [5.758, 2.011], size: [0.484, 1.084], height: 0.8, yaw_deg: 0.0}
  - {center: [3.654, 2.522], size: [0.376, 1.074], height: 0.52, yaw_deg: 109.2}
