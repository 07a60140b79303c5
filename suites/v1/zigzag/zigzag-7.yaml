# aif scene random --family zigzag --seed 7 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0258; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.68, 3.168]
object: [4.524, 2.552]
obstacles:
  - {center: [1.995, 3.428], size: [0.088, 5.224], height: 0.5, yaw_deg: 0.0}
  - {center: [3.951, 2.556], size: [0.088, 5.192], height: 0.5, yaw_deg: 0.0}
