# aif scene random --family zigzag --seed 25 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0282; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.937, 0.829]
object: [2.272, 5.41]
obstacles:
  - {center: [2.543, 1.945], size: [5.166, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.503, 3.852], size: [5.074, 0.102], height: 0.5, yaw_deg: 0.0}
