# aif scene random --family zigzag --seed 4 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0341; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.389, 4.638]
object: [2.64, 0.6]
obstacles:
  - {center: [3.463, 1.805], size: [5.154, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [2.539, 4.002], size: [5.158, 0.112], height: 0.5, yaw_deg: 0.0}
