# aif scene random --family house --seed 7 --min-gap 0.8 --min-separation 3
# floor covered 0.0995; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.34, height: 9.56, wall_thickness: 0.1, wall_height: 0.5}
home: [1.82, 0.727]
object: [4.666, 2.169]
obstacles:
  - {center: [2.828, 1.847], size: [0.112, 3.774], height: 0.5, yaw_deg: 0.0}
  - {center: [2.828, 6.333], size: [0.112, 3.366], height: 0.5, yaw_deg: 0.0}
  - {center: [2.828, 9.232], size: [0.112, 0.736], height: 0.5, yaw_deg: 0.0}
  - {center: [5.432, 0.306], size: [0.112, 0.692], height: 0.5, yaw_deg: 0.0}
  - {center: [5.432, 3.193], size: [0.112, 3.274], height: 0.5, yaw_deg: 0.0}
  - {center: [5.432, 6.518], size: [0.112, 1.504], height: 0.5, yaw_deg: 0.0}
  - {center: [5.432, 8.879], size: [0.112, 1.442], height: 0.5, yaw_deg: 0.0}
  - {center: [8.436, 0.414], size: [0.112, 0.908], height: 0.5, yaw_deg: 0.0}
  - {center: [8.436, 2.813], size: [0.112, 2.35], height: 0.5, yaw_deg: 0.0}
  - {center: [8.436, 6.377], size: [0.112, 2.834], height: 0.5, yaw_deg: 0.0}
  - {center: [8.436, 9.1], size: [0.112, 1.0], height: 0.5, yaw_deg: 0.0}
  - {center: [0.463, 3.018], size: [1.006, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [5.802, 3.018], size: [7.74, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [11.006, 3.018], size: [0.748, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [2.097, 6.326], size: [4.274, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [6.126, 6.326], size: [2.216, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [8.772, 6.326], size: [1.488, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [10.827, 6.326], size: [1.106, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [0.751, 1.726], size: [1.502, 0.548], height: 0.41, yaw_deg: 0.0}
  - {center: [6.935, 0.538], size: [0.454, 1.076], height: 0.61, yaw_deg: 0.0}
  - {center: [9.75, 0.332], size: [0.906, 0.664], height: 0.5, yaw_deg: 0.0}
  - {center: [0.268, 4.788], size: [0.536, 1.02], height: 0.65, yaw_deg: 0.0}
  - {center: [4.029, 4.625], size: [1.052, 0.52], height: 0.43, yaw_deg: 86.8}
  - {center: [10.708, 4.224], size: [1.264, 0.552], height: 0.84, yaw_deg: 0.0}
  - {center: [0.303, 7.829], size: [0.606, 1.174], height: 0.83, yaw_deg: 0.0}
  - {center: [4.133, 8.088], size: [0.93, 0.542], height: 0.79, yaw_deg: 72.1}
  - {center: [6.886, 9.346], size: [0.766, 0.428], height: 0.55, yaw_deg: 0.0}
  - {center: [6.945, 7.841], size: [1.0, 0.378], height: 0.55, yaw_deg: 161.0}
  - {center: [10.019, 9.187], size: [1.016, 0.746], height: 0.73, yaw_deg: 0.0}
