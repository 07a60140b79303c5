# aif scene random --family zigzag --seed 37 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0398; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.58, 4.572]
object: [5.042, 3.769]
obstacles:
  - {center: [1.406, 2.516], size: [0.098, 5.112], height: 0.5, yaw_deg: 0.0}
  - {center: [2.88, 3.45], size: [0.098, 5.18], height: 0.5, yaw_deg: 0.0}
  - {center: [4.353, 2.535], size: [0.098, 5.15], height: 0.5, yaw_deg: 0.0}
