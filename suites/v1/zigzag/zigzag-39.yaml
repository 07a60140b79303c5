# aif scene random --family zigzag --seed 39 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0337; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.016, 2.545]
object: [5.18, 4.567]
obstacles:
  - {center: [1.874, 2.51], size: [0.114, 5.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.905, 3.501], size: [0.114, 5.078], height: 0.5, yaw_deg: 0.0}
