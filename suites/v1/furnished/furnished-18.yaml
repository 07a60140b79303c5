# aif scene random --seed 18 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1192; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.885, 3.439]
object: [1.487, 1.328]
obstacles:
  - {center: [2.496, 4.353], size: [1.116, 0.874], height: 0.78, yaw_deg: 164.3}
  - {center: [5.44, 3.618], size: [1.12, 0.74], height: 0.51, yaw_deg: 0.0}
  - {center: [2.687, 2.453], size: [0.602, 1.194], height: 0.61, yaw_deg: 97.0}
  - {center: [3.0, 0.665], size: [0.536, 1.33], height: 0.41, yaw_deg: 0.0}
  - {center: [5.368, 1.717], size: [1.264, 0.52], height: 0.88, yaw_deg: 0.0}
  - {center: [0.362, 4.696], size: [0.724, 0.586], height: 0.56, yaw_deg: 0.0}
