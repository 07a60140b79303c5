# aif scene random --family utrap --seed 38 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0356; 6 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.251, 0.798]
object: [3.401, 4.83]
obstacles:
  - {center: [3.019, 3.738], size: [0.14, 2.078], height: 0.5, yaw_deg: -90.2}
  - {center: [3.985, 2.857], size: [1.756, 0.14], height: 0.5, yaw_deg: -90.2}
  - {center: [2.047, 2.863], size: [1.756, 0.14], height: 0.5, yaw_deg: -90.2}
  - {center: [4.403, 5.458], size: [0.486, 1.084], height: 0.56, yaw_deg: 0.0}
