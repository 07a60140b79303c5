# aif scene random --seed 28 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1191; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.656, 1.25]
object: [2.064, 4.446]
obstacles:
  - {center: [3.619, 1.58], size: [1.2, 0.726], height: 0.59, yaw_deg: 31.4}
  - {center: [5.732, 1.983], size: [0.536, 1.546], height: 0.74, yaw_deg: 0.0}
  - {center: [1.705, 5.548], size: [0.858, 0.904], height: 0.72, yaw_deg: 0.0}
  - {center: [5.34, 4.499], size: [1.32, 0.536], height: 0.83, yaw_deg: 0.0}
  - {center: [1.901, 0.264], size: [1.27, 0.528], height: 0.78, yaw_deg: 0.0}
  - {center: [3.705, 5.768], size: [1.004, 0.464], height: 0.5, yaw_deg: 0.0}
