# aif scene random --family zigzag --seed 32 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0337; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.5, 0.9]
object: [1.315, 3.039]
obstacles:
  - {center: [1.894, 3.482], size: [0.116, 5.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.901, 2.501], size: [0.116, 5.082], height: 0.5, yaw_deg: 0.0}
