# aif scene random --family utrap --seed 29 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0270; 3 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.348, 5.445]
object: [5.248, 2.586]
obstacles:
  - {center: [4.255, 3.133], size: [0.104, 1.974], height: 0.5, yaw_deg: 131.6}
  - {center: [2.973, 3.169], size: [1.756, 0.104], height: 0.5, yaw_deg: 131.6}
  - {center: [4.371, 4.41], size: [1.756, 0.104], height: 0.5, yaw_deg: 131.6}
  - {center: [1.912, 2.353], size: [0.976, 0.422], height: 0.88, yaw_deg: 154.3}
