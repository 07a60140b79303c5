# aif scene random --seed 20 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1196; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.026, 4.896]
object: [3.878, 1.143]
obstacles:
  - {center: [2.472, 5.421], size: [0.918, 1.158], height: 0.47, yaw_deg: 0.0}
  - {center: [0.579, 4.231], size: [1.158, 0.886], height: 0.55, yaw_deg: 0.0}
  - {center: [4.149, 0.274], size: [1.5, 0.548], height: 0.41, yaw_deg: 0.0}
  - {center: [2.063, 0.313], size: [0.986, 0.626], height: 0.64, yaw_deg: 0.0}
  - {center: [5.806, 4.202], size: [0.388, 1.052], height: 0.57, yaw_deg: 0.0}
  - {center: [2.24, 1.954], size: [0.802, 0.476], height: 0.49, yaw_deg: 1.3}
