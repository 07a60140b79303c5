# aif scene random --seed 39 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1200; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.77, 0.948]
object: [1.423, 3.989]
obstacles:
  - {center: [1.694, 5.696], size: [1.6, 0.608], height: 0.71, yaw_deg: 0.0}
  - {center: [0.29, 1.808], size: [0.58, 1.526], height: 0.51, yaw_deg: 0.0}
  - {center: [5.462, 4.276], size: [1.076, 0.782], height: 0.46, yaw_deg: 0.0}
  - {center: [5.715, 1.779], size: [0.57, 1.188], height: 0.5, yaw_deg: 0.0}
  - {center: [1.751, 0.248], size: [1.146, 0.496], height: 0.58, yaw_deg: 0.0}
  - {center: [0.178, 3.965], size: [0.356, 1.056], height: 0.82, yaw_deg: 0.0}
