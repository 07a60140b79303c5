# aif scene random --seed 21 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1208; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.674, 4.465]
object: [2.456, 0.978]
obstacles:
  - {center: [2.109, 5.691], size: [1.802, 0.618], height: 0.51, yaw_deg: 0.0}
  - {center: [3.7, 1.924], size: [0.8, 1.14], height: 0.45, yaw_deg: 76.4}
  - {center: [0.306, 3.97], size: [0.612, 1.422], height: 0.7, yaw_deg: 0.0}
  - {center: [5.734, 2.255], size: [0.532, 1.182], height: 0.69, yaw_deg: 0.0}
  - {center: [5.754, 4.296], size: [0.492, 0.826], height: 0.6, yaw_deg: 0.0}
  - {center: [4.337, 0.189], size: [1.032, 0.378], height: 0.81, yaw_deg: 0.0}
