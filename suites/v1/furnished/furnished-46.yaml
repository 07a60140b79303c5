# aif scene random --seed 46 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1203; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.703, 2.339]
object: [4.67, 5.372]
obstacles:
  - {center: [3.633, 5.245], size: [0.624, 1.51], height: 0.45, yaw_deg: 0.0}
  - {center: [2.298, 1.874], size: [0.716, 1.192], height: 0.59, yaw_deg: 25.8}
  - {center: [0.359, 3.306], size: [0.718, 1.096], height: 0.46, yaw_deg: 0.0}
  - {center: [5.57, 3.964], size: [0.86, 0.846], height: 0.81, yaw_deg: 0.0}
  - {center: [0.578, 1.331], size: [1.156, 0.454], height: 0.46, yaw_deg: 0.0}
  - {center: [5.711, 1.901], size: [0.578, 0.838], height: 0.62, yaw_deg: 0.0}
