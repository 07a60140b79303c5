# aif scene random --family divider --seed 31 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0575; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.473, 3.917]
object: [4.554, 1.225]
obstacles:
  - {center: [3.536, 1.406], size: [0.104, 2.892], height: 0.5, yaw_deg: 0.0}
  - {center: [3.536, 4.847], size: [0.104, 2.386], height: 0.5, yaw_deg: 0.0}
  - {center: [0.209, 1.789], size: [0.418, 1.096], height: 0.85, yaw_deg: 0.0}
  - {center: [0.403, 3.558], size: [0.806, 0.374], height: 0.53, yaw_deg: 0.0}
  - {center: [5.796, 3.242], size: [0.408, 1.076], height: 0.41, yaw_deg: 0.0}
  - {center: [5.576, 4.945], size: [0.848, 0.448], height: 0.57, yaw_deg: 0.0}
