# aif scene random --family narrow-door --seed 35 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0549; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.651, 4.688]
object: [4.492, 2.787]
obstacles:
  - {center: [3.232, 1.391], size: [0.098, 2.862], height: 0.5, yaw_deg: 0.0}
  - {center: [3.232, 4.733], size: [0.098, 2.614], height: 0.5, yaw_deg: 0.0}
  - {center: [1.54, 3.355], size: [1.034, 0.58], height: 0.46, yaw_deg: 65.4}
  - {center: [5.555, 1.212], size: [0.89, 0.586], height: 0.42, yaw_deg: 0.0}
  - {center: [5.82, 4.076], size: [0.36, 0.884], height: 0.84, yaw_deg: 0.0}
