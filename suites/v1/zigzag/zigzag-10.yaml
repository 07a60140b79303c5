# aif scene random --family zigzag --seed 10 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0228; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.032, 1.166]
object: [1.742, 4.586]
obstacles:
  - {center: [2.568, 2.044], size: [5.216, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [3.468, 3.878], size: [5.144, 0.09], height: 0.5, yaw_deg: 0.0}
