# aif scene random --seed 3 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1200; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.684, 2.641]
object: [5.285, 4.846]
obstacles:
  - {center: [4.425, 3.066], size: [1.14, 0.8], height: 0.73, yaw_deg: 137.6}
  - {center: [1.776, 0.603], size: [0.726, 1.206], height: 0.48, yaw_deg: 0.0}
  - {center: [0.721, 3.742], size: [1.442, 0.554], height: 0.76, yaw_deg: 0.0}
  - {center: [3.096, 5.515], size: [0.638, 0.97], height: 0.43, yaw_deg: 0.0}
  - {center: [1.297, 5.44], size: [0.506, 1.12], height: 0.88, yaw_deg: 0.0}
  - {center: [4.711, 0.368], size: [0.744, 0.736], height: 0.59, yaw_deg: 0.0}
