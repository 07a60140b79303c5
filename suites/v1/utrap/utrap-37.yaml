# aif scene random --family utrap --seed 37 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0252; 21 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.647, 1.154]
object: [1.932, 4.583]
obstacles:
  - {center: [1.978, 3.723], size: [0.088, 1.92], height: 0.5, yaw_deg: -91.8}
  - {center: [2.868, 2.878], size: [1.632, 0.088], height: 0.5, yaw_deg: -91.8}
  - {center: [1.037, 2.936], size: [1.632, 0.088], height: 0.5, yaw_deg: -91.8}
  - {center: [4.62, 5.782], size: [1.032, 0.436], height: 0.55, yaw_deg: 0.0}
