# aif scene random --seed 23 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1202; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.793, 1.861]
object: [0.541, 5.304]
obstacles:
  - {center: [0.736, 3.957], size: [1.472, 0.642], height: 0.77, yaw_deg: 0.0}
  - {center: [3.007, 5.711], size: [1.586, 0.578], height: 0.74, yaw_deg: 0.0}
  - {center: [2.17, 1.886], size: [1.454, 0.576], height: 0.71, yaw_deg: 138.3}
  - {center: [5.55, 4.019], size: [0.9, 0.764], height: 0.57, yaw_deg: 0.0}
  - {center: [3.602, 3.494], size: [0.77, 0.688], height: 0.65, yaw_deg: 8.9}
  - {center: [0.239, 1.632], size: [0.478, 0.846], height: 0.69, yaw_deg: 0.0}
