# aif scene random --family zigzag --seed 5 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0283; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.143, 4.953]
object: [2.904, 0.924]
obstacles:
  - {center: [3.452, 1.976], size: [5.176, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [2.507, 4.192], size: [5.094, 0.1], height: 0.5, yaw_deg: 0.0}
