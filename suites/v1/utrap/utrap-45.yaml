# aif scene random --family utrap --seed 45 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0316; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.832, 2.122]
object: [3.42, 4.953]
obstacles:
  - {center: [3.145, 3.937], size: [0.132, 2.216], height: 0.5, yaw_deg: -126.0}
  - {center: [3.577, 2.759], size: [1.398, 0.132], height: 0.5, yaw_deg: -126.0}
  - {center: [1.891, 3.984], size: [1.398, 0.132], height: 0.5, yaw_deg: -126.0}
  - {center: [2.104, 5.79], size: [1.184, 0.42], height: 0.73, yaw_deg: 0.0}
