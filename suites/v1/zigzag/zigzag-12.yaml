# aif scene random --family zigzag --seed 12 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0508; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.239, 0.816]
object: [5.203, 5.208]
obstacles:
  - {center: [3.47, 1.399], size: [5.14, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [2.545, 3.138], size: [5.17, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [3.515, 4.622], size: [5.05, 0.114], height: 0.5, yaw_deg: 0.0}
