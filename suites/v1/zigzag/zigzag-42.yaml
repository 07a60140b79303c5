# aif scene random --family zigzag --seed 42 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0284; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.477, 4.612]
object: [4.479, 0.642]
obstacles:
  - {center: [3.433, 1.813], size: [5.214, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [2.505, 3.858], size: [5.09, 0.1], height: 0.5, yaw_deg: 0.0}
