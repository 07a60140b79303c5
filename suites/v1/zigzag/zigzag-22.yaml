# aif scene random --family zigzag --seed 22 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0425; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.574, 5.322]
object: [5.218, 5.423]
obstacles:
  - {center: [1.426, 3.508], size: [0.1, 5.064], height: 0.5, yaw_deg: 0.0}
  - {center: [3.108, 2.552], size: [0.1, 5.184], height: 0.5, yaw_deg: 0.0}
  - {center: [4.56, 3.45], size: [0.1, 5.18], height: 0.5, yaw_deg: 0.0}
