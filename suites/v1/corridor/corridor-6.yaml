# aif scene random --family corridor --seed 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0443; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.678, height: 8.98, wall_thickness: 0.1, wall_height: 0.5}
home: [1.867, 8.388]
object: [1.867, 0.906]
obstacles:
  - {center: [1.314, 0.366], size: [0.084, 0.812], height: 0.5, yaw_deg: 0.0}
  - {center: [1.314, 2.222], size: [0.084, 0.964], height: 0.5, yaw_deg: 0.0}
  - {center: [1.314, 4.042], size: [0.084, 0.856], height: 0.5, yaw_deg: 0.0}
  - {center: [1.314, 6.296], size: [0.084, 1.884], height: 0.5, yaw_deg: 0.0}
  - {center: [1.314, 8.586], size: [0.084, 0.868], height: 0.5, yaw_deg: 0.0}
  - {center: [2.412, 0.429], size: [0.084, 0.938], height: 0.5, yaw_deg: 0.0}
  - {center: [2.412, 2.378], size: [0.084, 0.964], height: 0.5, yaw_deg: 0.0}
  - {center: [2.412, 4.502], size: [0.084, 1.384], height: 0.5, yaw_deg: 0.0}
  - {center: [2.412, 6.659], size: [0.084, 1.13], height: 0.5, yaw_deg: 0.0}
  - {center: [2.412, 8.599], size: [0.084, 0.842], height: 0.5, yaw_deg: 0.0}
  - {center: [0.658, 2.024], size: [1.396, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [0.658, 3.9379999999999997], size: [1.396, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [0.658, 6.286], size: [1.396, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [3.044, 2.34], size: [1.348, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [3.044, 4.288], size: [1.348, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [3.044, 6.542], size: [1.348, 0.084], height: 0.5, yaw_deg: 0.0}
