# aif scene random --family zigzag --seed 26 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0507; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.065, 3.463]
object: [0.625, 3.766]
obstacles:
  - {center: [1.598, 2.561], size: [0.112, 5.202], height: 0.5, yaw_deg: 0.0}
  - {center: [2.981, 3.514], size: [0.112, 5.052], height: 0.5, yaw_deg: 0.0}
  - {center: [4.465, 2.496], size: [0.112, 5.072], height: 0.5, yaw_deg: 0.0}
