# aif scene random --family zigzag --seed 33 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0310; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.282, 5.069]
object: [3.666, 0.859]
obstacles:
  - {center: [2.552, 2.029], size: [5.184, 0.108], height: 0.5, yaw_deg: 0.0}
  - {center: [3.512, 3.996], size: [5.056, 0.108], height: 0.5, yaw_deg: 0.0}
