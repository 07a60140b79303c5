# aif scene random --seed 7 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1198; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.387, 1.434]
object: [1.574, 4.491]
obstacles:
  - {center: [4.288, 3.692], size: [1.356, 0.656], height: 0.41, yaw_deg: 151.7}
  - {center: [2.784, 5.618], size: [1.09, 0.764], height: 0.77, yaw_deg: 0.0}
  - {center: [2.519, 3.255], size: [0.536, 1.474], height: 0.83, yaw_deg: 26.5}
  - {center: [2.707, 0.55], size: [0.602, 1.1], height: 0.83, yaw_deg: 0.0}
  - {center: [0.357, 2.46], size: [0.714, 0.87], height: 0.68, yaw_deg: 0.0}
  - {center: [5.758, 1.5], size: [0.484, 1.082], height: 0.78, yaw_deg: 0.0}
