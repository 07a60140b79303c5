# aif scene random --family zigzag --seed 47 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0253; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.875, 1.65]
object: [4.719, 4.101]
obstacles:
  - {center: [2.022, 2.528], size: [0.092, 5.136], height: 0.5, yaw_deg: 0.0}
  - {center: [4.028, 3.512], size: [0.092, 5.056], height: 0.5, yaw_deg: 0.0}
