# aif scene random --seed 25 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1199; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.533, 1.098]
object: [1.154, 4.633]
obstacles:
  - {center: [3.513, 3.481], size: [1.36, 0.69], height: 0.82, yaw_deg: 81.6}
  - {center: [5.62, 2.113], size: [0.76, 1.208], height: 0.52, yaw_deg: 0.0}
  - {center: [1.526, 2.525], size: [1.078, 0.694], height: 0.55, yaw_deg: 24.5}
  - {center: [2.067, 0.301], size: [0.954, 0.602], height: 0.51, yaw_deg: 0.0}
  - {center: [4.242, 0.318], size: [0.902, 0.636], height: 0.73, yaw_deg: 0.0}
  - {center: [3.107, 5.626], size: [0.756, 0.748], height: 0.62, yaw_deg: 0.0}
