# aif scene random --seed 29 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1210; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.616, 1.068]
object: [2.778, 3.763]
obstacles:
  - {center: [4.245, 2.614], size: [1.37, 0.708], height: 0.83, yaw_deg: 122.9}
  - {center: [1.912, 2.353], size: [1.44, 0.57], height: 0.4, yaw_deg: 154.3}
  - {center: [2.721, 0.4], size: [0.996, 0.8], height: 0.58, yaw_deg: 0.0}
  - {center: [2.553, 5.491], size: [0.728, 1.018], height: 0.79, yaw_deg: 0.0}
  - {center: [0.247, 3.849], size: [0.494, 1.004], height: 0.61, yaw_deg: 0.0}
  - {center: [5.783, 4.542], size: [0.434, 1.138], height: 0.65, yaw_deg: 0.0}
