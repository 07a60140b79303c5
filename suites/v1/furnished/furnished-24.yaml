# aif scene random --seed 24 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1179; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.446, 1.169]
object: [1.384, 5.394]
obstacles:
  - {center: [5.551, 4.047], size: [0.898, 1.122], height: 0.58, yaw_deg: 0.0}
  - {center: [1.736, 2.879], size: [0.526, 1.486], height: 0.58, yaw_deg: 12.9}
  - {center: [4.391, 1.53], size: [1.378, 0.558], height: 0.42, yaw_deg: 148.2}
  - {center: [2.757, 0.502], size: [0.766, 1.004], height: 0.8, yaw_deg: 0.0}
  - {center: [3.485, 4.491], size: [0.878, 0.698], height: 0.85, yaw_deg: 99.1}
  - {center: [0.198, 3.709], size: [0.396, 0.766], height: 0.76, yaw_deg: 0.0}
