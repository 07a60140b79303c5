# aif scene random --family zigzag --seed 28 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0281; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.988, 1.004]
object: [4.209, 4.946]
obstacles:
  - {center: [2.501, 1.925], size: [5.082, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [3.484, 4.131], size: [5.112, 0.096], height: 0.5, yaw_deg: 0.0}
