# aif scene random --family zigzag --seed 44 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0339; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.186, 4.916]
object: [4.394, 0.738]
obstacles:
  - {center: [2.534, 1.819], size: [5.148, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.494, 4.067], size: [5.092, 0.118], height: 0.5, yaw_deg: 0.0}
