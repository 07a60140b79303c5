# aif scene random --family zigzag --seed 13 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0280; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.257, 0.851]
object: [0.824, 5.174]
obstacles:
  - {center: [2.52, 1.827], size: [5.12, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [3.52, 3.93], size: [5.04, 0.104], height: 0.5, yaw_deg: 0.0}
