# aif scene random --seed 17 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1181; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.249, 3.007]
object: [0.568, 1.06]
obstacles:
  - {center: [3.595, 5.273], size: [0.738, 1.454], height: 0.54, yaw_deg: 0.0}
  - {center: [0.479, 2.279], size: [0.958, 1.022], height: 0.9, yaw_deg: 0.0}
  - {center: [5.32, 2.151], size: [1.36, 0.576], height: 0.89, yaw_deg: 0.0}
  - {center: [1.93, 5.694], size: [0.85, 0.612], height: 0.58, yaw_deg: 0.0}
  - {center: [5.667, 4.266], size: [0.666, 0.752], height: 0.78, yaw_deg: 0.0}
  - {center: [3.244, 0.208], size: [0.886, 0.416], height: 0.89, yaw_deg: 0.0}
