# aif scene random --family zigzag --seed 18 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0428; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.666, 3.196]
object: [5.366, 1.187]
obstacles:
  - {center: [1.563, 2.506], size: [0.1, 5.092], height: 0.5, yaw_deg: 0.0}
  - {center: [2.909, 3.437], size: [0.1, 5.206], height: 0.5, yaw_deg: 0.0}
  - {center: [4.468, 2.577], size: [0.1, 5.234], height: 0.5, yaw_deg: 0.0}
