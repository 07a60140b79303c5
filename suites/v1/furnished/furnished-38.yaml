# aif scene random --seed 38 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1200; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.47, 1.423]
object: [1.288, 0.936]
obstacles:
  - {center: [0.64, 3.615], size: [1.28, 0.702], height: 0.83, yaw_deg: 0.0}
  - {center: [2.674, 3.147], size: [1.622, 0.55], height: 0.58, yaw_deg: 51.6}
  - {center: [4.301, 0.534], size: [0.822, 1.068], height: 0.89, yaw_deg: 0.0}
  - {center: [3.448, 5.645], size: [1.12, 0.71], height: 0.51, yaw_deg: 0.0}
  - {center: [5.766, 4.604], size: [0.468, 0.942], height: 0.75, yaw_deg: 0.0}
  - {center: [1.074, 5.473], size: [0.396, 1.054], height: 0.78, yaw_deg: 0.0}
