# aif scene random --family corridor --seed 28 --min-gap 0.8 --min-separation 3
# floor covered 0.0510; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 8.46, height: 3.284, wall_thickness: 0.1, wall_height: 0.5}
home: [7.936, 1.662]
object: [0.84, 1.664]
obstacles:
  - {center: [0.42, 1.112], size: [0.92, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [2.292, 1.112], size: [0.992, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [4.161, 1.112], size: [1.018, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [6.154, 1.112], size: [0.98, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [8.032, 1.112], size: [0.936, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.139, 2.264], size: [0.358, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [2.189, 2.264], size: [1.762, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [4.396, 2.264], size: [0.712, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [6.072, 2.264], size: [0.688, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [7.908, 2.264], size: [1.184, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [2.262, 0.559], size: [0.092, 1.198], height: 0.5, yaw_deg: 0.0}
  - {center: [4.37, 0.559], size: [0.092, 1.198], height: 0.5, yaw_deg: 0.0}
  - {center: [6.166, 0.559], size: [0.092, 1.198], height: 0.5, yaw_deg: 0.0}
  - {center: [2.356, 2.771], size: [0.092, 1.106], height: 0.5, yaw_deg: 0.0}
  - {center: [4.496, 2.771], size: [0.092, 1.106], height: 0.5, yaw_deg: 0.0}
  - {center: [6.126, 2.771], size: [0.092, 1.106], height: 0.5, yaw_deg: 0.0}
