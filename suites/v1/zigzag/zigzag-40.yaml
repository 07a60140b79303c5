# aif scene random --family zigzag --seed 40 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0283; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.209, 5.393]
object: [5.294, 1.319]
obstacles:
  - {center: [2.535, 2.053], size: [5.15, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.492, 3.936], size: [5.096, 0.1], height: 0.5, yaw_deg: 0.0}
