# aif scene random --family corridor --seed 39 --min-gap 0.8 --min-separation 3
# floor covered 0.0543; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.7, height: 3.498, wall_thickness: 0.1, wall_height: 0.5}
home: [9.05, 1.832]
object: [0.532, 1.832]
obstacles:
  - {center: [0.258, 1.288], size: [0.596, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.182, 1.288], size: [1.376, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [4.165, 1.288], size: [0.738, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [5.916, 1.288], size: [1.108, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [7.791, 1.288], size: [0.958, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [9.413, 1.288], size: [0.654, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [0.158, 2.412], size: [0.396, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.041, 2.412], size: [1.466, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [4.278, 2.412], size: [1.048, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [6.002, 2.412], size: [0.72, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [8.474, 2.412], size: [2.532, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [1.81, 0.646], size: [0.088, 1.372], height: 0.5, yaw_deg: 0.0}
  - {center: [4.058, 0.646], size: [0.088, 1.372], height: 0.5, yaw_deg: 0.0}
  - {center: [5.662, 0.646], size: [0.088, 1.372], height: 0.5, yaw_deg: 0.0}
  - {center: [7.768, 0.646], size: [0.088, 1.372], height: 0.5, yaw_deg: 0.0}
  - {center: [2.158, 2.953], size: [0.088, 1.17], height: 0.5, yaw_deg: 0.0}
  - {center: [4.2219999999999995, 2.953], size: [0.088, 1.17], height: 0.5, yaw_deg: 0.0}
  - {center: [5.962, 2.953], size: [0.088, 1.17], height: 0.5, yaw_deg: 0.0}
