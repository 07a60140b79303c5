# aif scene random --family zigzag --seed 6 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0343; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.755, 5.355]
object: [5.127, 0.922]
obstacles:
  - {center: [3.44, 1.832], size: [5.2, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [2.541, 4.012], size: [5.162, 0.118], height: 0.5, yaw_deg: 0.0}
