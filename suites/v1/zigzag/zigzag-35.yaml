# aif scene random --family zigzag --seed 35 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0341; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.901, 5.275]
object: [2.721, 1.268]
obstacles:
  - {center: [3.42, 2.166], size: [5.24, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [2.489, 4.023], size: [5.058, 0.116], height: 0.5, yaw_deg: 0.0}
