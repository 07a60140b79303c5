# aif scene random --seed 26 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1198; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.191, 4.225]
object: [4.449, 0.684]
obstacles:
  - {center: [2.076, 5.23], size: [0.612, 1.54], height: 0.45, yaw_deg: 0.0}
  - {center: [3.187, 2.991], size: [1.186, 0.738], height: 0.68, yaw_deg: 88.1}
  - {center: [0.286, 3.523], size: [0.572, 1.51], height: 0.85, yaw_deg: 0.0}
  - {center: [0.624, 1.402], size: [1.248, 0.488], height: 0.89, yaw_deg: 0.0}
  - {center: [5.754, 2.756], size: [0.492, 1.174], height: 0.63, yaw_deg: 0.0}
  - {center: [2.109, 0.212], size: [1.066, 0.424], height: 0.57, yaw_deg: 0.0}
