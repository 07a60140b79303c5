# aif scene random --seed 22 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1174; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.307, 3.678]
object: [1.765, 4.909]
obstacles:
  - {center: [3.745, 4.459], size: [1.774, 0.606], height: 0.54, yaw_deg: 1.8}
  - {center: [5.701, 2.138], size: [0.598, 1.586], height: 0.63, yaw_deg: 0.0}
  - {center: [0.527, 3.751], size: [1.054, 0.596], height: 0.53, yaw_deg: 0.0}
  - {center: [2.47, 1.991], size: [1.222, 0.502], height: 0.75, yaw_deg: 23.3}
  - {center: [1.959, 0.226], size: [1.22, 0.452], height: 0.87, yaw_deg: 0.0}
  - {center: [3.941, 0.237], size: [0.852, 0.474], height: 0.83, yaw_deg: 0.0}
