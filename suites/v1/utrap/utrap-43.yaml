# aif scene random --family utrap --seed 43 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0225; 4 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.677, 1.494]
object: [3.894, 2.462]
obstacles:
  - {center: [3.066, 2.324], size: [0.092, 2.128], height: 0.5, yaw_deg: -167.8}
  - {center: [2.652, 1.193], size: [1.288, 0.092], height: 0.5, yaw_deg: -167.8}
  - {center: [2.221, 3.183], size: [1.288, 0.092], height: 0.5, yaw_deg: -167.8}
  - {center: [5.562, 3.005], size: [0.876, 0.446], height: 0.87, yaw_deg: 0.0}
