# aif scene random --family utrap --seed 41 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0305; 4 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.692, 5.423]
object: [3.421, 1.601]
obstacles:
  - {center: [2.8, 2.446], size: [0.096, 2.424], height: 0.5, yaw_deg: 102.0}
  - {center: [1.474, 3.086], size: [1.802, 0.096], height: 0.5, yaw_deg: 102.0}
  - {center: [3.752, 3.57], size: [1.802, 0.096], height: 0.5, yaw_deg: 102.0}
  - {center: [5.445, 4.18], size: [1.11, 0.476], height: 0.59, yaw_deg: 0.0}
