# aif scene random --seed 13 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1199; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.955, 1.094]
object: [2.127, 5.488]
obstacles:
  - {center: [4.125, 2.604], size: [1.304, 0.746], height: 0.81, yaw_deg: 62.9}
  - {center: [2.336, 3.402], size: [0.694, 1.372], height: 0.86, yaw_deg: 98.6}
  - {center: [5.451, 4.319], size: [1.098, 0.714], height: 0.55, yaw_deg: 0.0}
  - {center: [0.242, 1.515], size: [0.484, 1.26], height: 0.42, yaw_deg: 0.0}
  - {center: [3.261, 0.514], size: [0.522, 1.028], height: 0.85, yaw_deg: 0.0}
  - {center: [0.396, 3.392], size: [0.792, 0.588], height: 0.83, yaw_deg: 0.0}
