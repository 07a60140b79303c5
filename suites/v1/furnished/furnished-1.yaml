# aif scene random --seed 1 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1190; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.559, 1.301]
object: [0.663, 4.719]
obstacles:
  - {center: [4.51, 5.636], size: [1.354, 0.728], height: 0.47, yaw_deg: 0.0}
  - {center: [4.122, 3.28], size: [1.336, 0.612], height: 0.9, yaw_deg: 70.2}
  - {center: [1.931, 1.661], size: [1.076, 0.676], height: 0.42, yaw_deg: 96.6}
  - {center: [2.165, 3.822], size: [0.906, 0.728], height: 0.71, yaw_deg: 72.4}
  - {center: [2.332, 5.59], size: [0.714, 0.82], height: 0.62, yaw_deg: 0.0}
  - {center: [5.773, 3.513], size: [0.454, 1.194], height: 0.46, yaw_deg: 0.0}
