# aif scene random --seed 42 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1198; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.578, 1.833]
object: [3.463, 5.203]
obstacles:
  - {center: [4.117, 2.583], size: [1.676, 0.6], height: 0.75, yaw_deg: 134.2}
  - {center: [0.462, 3.575], size: [0.924, 1.068], height: 0.9, yaw_deg: 0.0}
  - {center: [2.467, 0.262], size: [1.472, 0.524], height: 0.46, yaw_deg: 0.0}
  - {center: [2.231, 5.764], size: [1.254, 0.472], height: 0.43, yaw_deg: 0.0}
  - {center: [4.436, 5.569], size: [0.59, 0.862], height: 0.53, yaw_deg: 0.0}
  - {center: [5.616, 3.754], size: [0.768, 0.596], height: 0.83, yaw_deg: 0.0}
