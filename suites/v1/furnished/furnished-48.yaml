# aif scene random --seed 48 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1195; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.211, 4.153]
object: [4.949, 0.579]
obstacles:
  - {center: [3.809, 5.406], size: [0.752, 1.188], height: 0.6, yaw_deg: 0.0}
  - {center: [1.439, 0.512], size: [0.852, 1.024], height: 0.53, yaw_deg: 0.0}
  - {center: [0.256, 3.861], size: [0.512, 1.522], height: 0.81, yaw_deg: 0.0}
  - {center: [2.717, 3.348], size: [1.15, 0.578], height: 0.71, yaw_deg: 31.2}
  - {center: [5.389, 2.287], size: [1.222, 0.514], height: 0.54, yaw_deg: 0.0}
  - {center: [2.825, 1.468], size: [1.03, 0.47], height: 0.69, yaw_deg: 119.4}
