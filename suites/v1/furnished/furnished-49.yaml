# aif scene random --seed 49 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1201; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.969, 0.623]
object: [1.132, 4.056]
obstacles:
  - {center: [5.622, 3.906], size: [0.756, 1.24], height: 0.82, yaw_deg: 0.0}
  - {center: [2.776, 5.589], size: [1.076, 0.822], height: 0.47, yaw_deg: 0.0}
  - {center: [3.769, 0.664], size: [0.646, 1.328], height: 0.54, yaw_deg: 0.0}
  - {center: [3.169, 3.103], size: [0.516, 1.45], height: 0.62, yaw_deg: 22.8}
  - {center: [1.339, 2.574], size: [0.466, 1.058], height: 0.46, yaw_deg: 20.9}
  - {center: [4.75, 5.688], size: [0.638, 0.624], height: 0.7, yaw_deg: 0.0}
