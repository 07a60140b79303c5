# aif scene random --seed 47 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1203; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.43, 1.319]
object: [3.353, 5.08]
obstacles:
  - {center: [3.542, 2.832], size: [1.364, 0.748], height: 0.52, yaw_deg: 131.8}
  - {center: [5.672, 2.088], size: [0.656, 1.432], height: 0.64, yaw_deg: 0.0}
  - {center: [0.641, 2.628], size: [1.282, 0.578], height: 0.82, yaw_deg: 0.0}
  - {center: [0.623, 1.274], size: [1.246, 0.49], height: 0.46, yaw_deg: 0.0}
  - {center: [2.835, 0.264], size: [1.04, 0.528], height: 0.75, yaw_deg: 0.0}
  - {center: [2.196, 5.794], size: [1.114, 0.412], height: 0.52, yaw_deg: 0.0}
