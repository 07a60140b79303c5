# aif scene random --family zigzag --seed 14 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0432; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.662, 5.204]
object: [0.953, 0.803]
obstacles:
  - {center: [3.442, 1.441], size: [5.196, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [2.575, 3.066], size: [5.23, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [3.427, 4.59], size: [5.226, 0.098], height: 0.5, yaw_deg: 0.0}
