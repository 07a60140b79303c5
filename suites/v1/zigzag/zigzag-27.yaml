# aif scene random --family zigzag --seed 27 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0228; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.936, 5.344]
object: [1.819, 0.995]
obstacles:
  - {center: [3.474, 1.905], size: [5.132, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [2.572, 4.093], size: [5.224, 0.082], height: 0.5, yaw_deg: 0.0}
