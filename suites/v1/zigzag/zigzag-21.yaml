# aif scene random --family zigzag --seed 21 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0479; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.246, 1.432]
object: [0.737, 3.656]
obstacles:
  - {center: [1.541, 3.485], size: [0.104, 5.11], height: 0.5, yaw_deg: 0.0}
  - {center: [3.001, 2.511], size: [0.104, 5.102], height: 0.5, yaw_deg: 0.0}
  - {center: [4.424, 3.491], size: [0.104, 5.098], height: 0.5, yaw_deg: 0.0}
