# aif scene random --seed 30 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1199; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.293, 1.944]
object: [1.414, 4.57]
obstacles:
  - {center: [0.322, 3.332], size: [0.644, 1.556], height: 0.79, yaw_deg: 0.0}
  - {center: [3.299, 5.388], size: [0.808, 1.224], height: 0.82, yaw_deg: 0.0}
  - {center: [1.137, 0.594], size: [0.618, 1.188], height: 0.56, yaw_deg: 0.0}
  - {center: [5.314, 1.943], size: [1.372, 0.51], height: 0.74, yaw_deg: 0.0}
  - {center: [5.563, 3.42], size: [0.874, 0.584], height: 0.69, yaw_deg: 0.0}
  - {center: [5.585, 4.817], size: [0.83, 0.462], height: 0.58, yaw_deg: 0.0}
