# aif scene random --seed 27 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1177; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.254, 0.93]
object: [0.65, 3.703]
obstacles:
  - {center: [5.689, 2.368], size: [0.622, 1.642], height: 0.53, yaw_deg: 0.0}
  - {center: [3.17, 2.337], size: [1.212, 0.798], height: 0.85, yaw_deg: 110.3}
  - {center: [0.667, 4.73], size: [1.334, 0.614], height: 0.75, yaw_deg: 0.0}
  - {center: [0.235, 1.906], size: [0.47, 1.272], height: 0.53, yaw_deg: 0.0}
  - {center: [3.637, 4.895], size: [1.084, 0.426], height: 0.73, yaw_deg: 177.1}
  - {center: [4.655, 0.247], size: [0.74, 0.494], height: 0.41, yaw_deg: 0.0}
