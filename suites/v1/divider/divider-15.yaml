# aif scene random --family divider --seed 15 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0405; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.197, 2.995]
object: [4.856, 4.813]
obstacles:
  - {center: [3.244, 0.586], size: [0.082, 1.252], height: 0.5, yaw_deg: 0.0}
  - {center: [3.244, 4.059], size: [0.082, 3.962], height: 0.5, yaw_deg: 0.0}
  - {center: [1.515, 5.62], size: [0.47, 0.76], height: 0.62, yaw_deg: 0.0}
  - {center: [5.713, 3.398], size: [0.574, 1.186], height: 0.8, yaw_deg: 0.0}
