# aif scene random --seed 6 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1199; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.961, 0.666]
object: [5.142, 4.556]
obstacles:
  - {center: [5.137, 2.776], size: [1.726, 0.642], height: 0.86, yaw_deg: 0.0}
  - {center: [3.263, 4.401], size: [1.512, 0.526], height: 0.73, yaw_deg: 33.2}
  - {center: [0.716, 3.867], size: [1.432, 0.512], height: 0.5, yaw_deg: 0.0}
  - {center: [0.65, 1.467], size: [1.3, 0.53], height: 0.72, yaw_deg: 0.0}
  - {center: [4.334, 0.524], size: [0.518, 1.048], height: 0.83, yaw_deg: 0.0}
  - {center: [1.584, 5.745], size: [0.878, 0.51], height: 0.63, yaw_deg: 0.0}
