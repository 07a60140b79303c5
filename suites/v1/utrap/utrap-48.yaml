# aif scene random --family utrap --seed 48 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0270; 10 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.91, 2.396]
object: [1.931, 4.364]
obstacles:
  - {center: [2.887, 3.918], size: [0.092, 2.14], height: 0.5, yaw_deg: -46.8}
  - {center: [4.166, 4.052], size: [1.556, 0.092], height: 0.5, yaw_deg: -46.8}
  - {center: [2.673, 2.65], size: [1.556, 0.092], height: 0.5, yaw_deg: -46.8}
  - {center: [4.251, 1.091], size: [0.492, 1.018], height: 0.61, yaw_deg: 92.2}
