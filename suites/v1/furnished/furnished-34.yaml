# aif scene random --seed 34 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1202; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.227, 4.483]
object: [5.169, 1.389]
obstacles:
  - {center: [2.68, 1.714], size: [1.616, 0.662], height: 0.79, yaw_deg: 108.9}
  - {center: [4.212, 2.238], size: [1.59, 0.558], height: 0.83, yaw_deg: 95.2}
  - {center: [0.331, 4.652], size: [0.662, 1.084], height: 0.41, yaw_deg: 0.0}
  - {center: [3.795, 5.517], size: [0.668, 0.966], height: 0.64, yaw_deg: 0.0}
  - {center: [0.239, 2.716], size: [0.478, 1.104], height: 0.66, yaw_deg: 0.0}
  - {center: [2.091, 5.723], size: [0.852, 0.554], height: 0.48, yaw_deg: 0.0}
