# aif scene random --family divider --seed 8 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0535; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.664, 4.758]
object: [4.829, 0.854]
obstacles:
  - {center: [0.421, 3.563], size: [0.922, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.929, 3.563], size: [4.222, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.411, 1.446], size: [0.822, 0.496], height: 0.56, yaw_deg: 0.0}
  - {center: [1.873, 0.427], size: [0.298, 0.854], height: 0.64, yaw_deg: 0.0}
  - {center: [5.456, 4.856], size: [1.088, 0.41], height: 0.71, yaw_deg: 0.0}
  - {center: [2.798, 5.802], size: [0.784, 0.396], height: 0.85, yaw_deg: 0.0}
