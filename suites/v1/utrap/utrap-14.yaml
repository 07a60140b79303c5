# aif scene random --family utrap --seed 14 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0414; 8 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.462, 4.117]
object: [1.632, 2.918]
obstacles:
  - {center: [2.549, 3.004], size: [0.132, 2.402], height: 0.5, yaw_deg: 37.0}
  - {center: [2.374, 4.294], size: [1.272, 0.132], height: 0.5, yaw_deg: 37.0}
  - {center: [3.74, 2.481], size: [1.272, 0.132], height: 0.5, yaw_deg: 37.0}
  - {center: [4.222, 5.492], size: [0.5, 1.016], height: 0.46, yaw_deg: 0.0}
  - {center: [5.796, 3.212], size: [0.408, 0.852], height: 0.85, yaw_deg: 0.0}
