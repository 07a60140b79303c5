# aif scene random --family zigzag --seed 30 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0286; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.594, 1.414]
object: [5.344, 3.44]
obstacles:
  - {center: [1.917, 3.45], size: [0.102, 5.18], height: 0.5, yaw_deg: 0.0}
  - {center: [4.111, 2.559], size: [0.102, 5.198], height: 0.5, yaw_deg: 0.0}
