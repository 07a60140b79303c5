# aif scene random --family utrap --seed 22 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0365; 8 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.982, 5.161]
object: [2.918, 2.242]
obstacles:
  - {center: [3.457, 3.306], size: [0.092, 1.808], height: 0.5, yaw_deg: 50.0}
  - {center: [3.305, 4.46], size: [1.572, 0.092], height: 0.5, yaw_deg: 50.0}
  - {center: [4.619, 3.357], size: [1.572, 0.092], height: 0.5, yaw_deg: 50.0}
  - {center: [5.799, 2.791], size: [0.402, 0.734], height: 0.57, yaw_deg: 0.0}
  - {center: [0.57, 4.011], size: [1.14, 0.512], height: 0.42, yaw_deg: 0.0}
