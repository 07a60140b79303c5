# aif scene random --seed 32 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1197; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.992, 2.799]
object: [1.671, 3.577]
obstacles:
  - {center: [2.848, 0.682], size: [0.676, 1.364], height: 0.42, yaw_deg: 0.0}
  - {center: [3.586, 5.427], size: [0.792, 1.146], height: 0.59, yaw_deg: 0.0}
  - {center: [0.3, 3.78], size: [0.6, 1.454], height: 0.62, yaw_deg: 0.0}
  - {center: [4.562, 0.603], size: [0.66, 1.206], height: 0.82, yaw_deg: 0.0}
  - {center: [5.524, 3.665], size: [0.952, 0.486], height: 0.74, yaw_deg: 0.0}
  - {center: [3.327, 3.13], size: [0.366, 0.974], height: 0.45, yaw_deg: 20.5}
