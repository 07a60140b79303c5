# aif scene random --seed 50 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1205; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.484, 1.483]
object: [0.921, 2.178]
obstacles:
  - {center: [4.206, 2.921], size: [0.594, 1.536], height: 0.84, yaw_deg: 161.8}
  - {center: [3.46, 5.471], size: [0.83, 1.058], height: 0.55, yaw_deg: 0.0}
  - {center: [2.457, 2.703], size: [1.348, 0.616], height: 0.85, yaw_deg: 100.4}
  - {center: [0.279, 3.93], size: [0.558, 1.274], height: 0.55, yaw_deg: 0.0}
  - {center: [1.468, 5.77], size: [1.326, 0.46], height: 0.48, yaw_deg: 0.0}
  - {center: [2.783, 0.477], size: [0.4, 0.954], height: 0.64, yaw_deg: 0.0}
