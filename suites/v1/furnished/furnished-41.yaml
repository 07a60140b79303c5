# aif scene random --seed 41 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1200; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.803, 1.041]
object: [3.373, 5.418]
obstacles:
  - {center: [0.777, 2.042], size: [1.554, 0.646], height: 0.88, yaw_deg: 0.0}
  - {center: [3.774, 3.843], size: [1.596, 0.574], height: 0.48, yaw_deg: 162.6}
  - {center: [0.576, 4.416], size: [1.152, 0.744], height: 0.8, yaw_deg: 0.0}
  - {center: [5.771, 4.516], size: [0.458, 1.32], height: 0.54, yaw_deg: 0.0}
  - {center: [4.67, 0.32], size: [0.902, 0.64], height: 0.56, yaw_deg: 0.0}
  - {center: [2.842, 1.631], size: [0.49, 0.744], height: 0.52, yaw_deg: 177.8}
