# aif scene random --seed 10 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1192; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.612, 2.618]
object: [4.024, 4.798]
obstacles:
  - {center: [1.944, 5.246], size: [0.598, 1.508], height: 0.55, yaw_deg: 0.0}
  - {center: [5.668, 3.938], size: [0.664, 1.334], height: 0.43, yaw_deg: 0.0}
  - {center: [5.419, 1.616], size: [1.162, 0.62], height: 0.64, yaw_deg: 0.0}
  - {center: [2.12, 0.471], size: [0.736, 0.942], height: 0.44, yaw_deg: 0.0}
  - {center: [3.39, 3.348], size: [0.56, 1.1], height: 0.55, yaw_deg: 2.2}
  - {center: [4.31, 5.769], size: [1.094, 0.462], height: 0.44, yaw_deg: 0.0}
