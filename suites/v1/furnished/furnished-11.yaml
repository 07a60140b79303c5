# aif scene random --seed 11 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1197; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.524, 2.659]
object: [1.001, 0.975]
obstacles:
  - {center: [2.099, 2.621], size: [1.174, 0.786], height: 0.87, yaw_deg: 160.4}
  - {center: [3.81, 4.318], size: [1.426, 0.628], height: 0.55, yaw_deg: 89.4}
  - {center: [0.322, 3.989], size: [0.644, 1.25], height: 0.71, yaw_deg: 0.0}
  - {center: [1.967, 0.579], size: [0.68, 1.158], height: 0.57, yaw_deg: 0.0}
  - {center: [5.57, 1.412], size: [0.86, 0.55], height: 0.41, yaw_deg: 0.0}
  - {center: [1.935, 5.809], size: [1.142, 0.382], height: 0.73, yaw_deg: 0.0}
