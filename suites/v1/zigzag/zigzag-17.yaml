# aif scene random --family zigzag --seed 17 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0426; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.736, 4.666]
object: [5.234, 1.389]
obstacles:
  - {center: [1.434, 3.459], size: [0.104, 5.162], height: 0.5, yaw_deg: 0.0}
  - {center: [2.93, 2.564], size: [0.104, 5.208], height: 0.5, yaw_deg: 0.0}
  - {center: [4.365, 3.492], size: [0.104, 5.096], height: 0.5, yaw_deg: 0.0}
