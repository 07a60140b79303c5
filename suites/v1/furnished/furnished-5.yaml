# aif scene random --seed 5 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1206; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.894, 2.7]
object: [0.758, 5.224]
obstacles:
  - {center: [3.906, 5.166], size: [0.614, 1.668], height: 0.77, yaw_deg: 0.0}
  - {center: [3.929, 1.948], size: [1.162, 0.868], height: 0.65, yaw_deg: 20.9}
  - {center: [0.406, 2.484], size: [0.812, 1.016], height: 0.84, yaw_deg: 0.0}
  - {center: [4.425, 0.236], size: [1.138, 0.472], height: 0.4, yaw_deg: 0.0}
  - {center: [5.735, 1.76], size: [0.53, 0.954], height: 0.86, yaw_deg: 0.0}
  - {center: [1.852, 5.685], size: [0.666, 0.63], height: 0.42, yaw_deg: 0.0}
