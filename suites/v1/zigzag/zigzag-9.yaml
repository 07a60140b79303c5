# aif scene random --family zigzag --seed 9 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0225; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.733, 5.165]
object: [5.03, 0.88]
obstacles:
  - {center: [3.463, 1.924], size: [5.154, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [2.49, 3.884], size: [5.06, 0.082], height: 0.5, yaw_deg: 0.0}
