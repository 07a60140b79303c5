# aif scene random --family zigzag --seed 43 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0511; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.679, 3.739]
object: [5.489, 5.185]
obstacles:
  - {center: [1.437, 3.459], size: [0.118, 5.162], height: 0.5, yaw_deg: 0.0}
  - {center: [3.118, 2.548], size: [0.118, 5.176], height: 0.5, yaw_deg: 0.0}
  - {center: [4.408, 3.483], size: [0.118, 5.114], height: 0.5, yaw_deg: 0.0}
