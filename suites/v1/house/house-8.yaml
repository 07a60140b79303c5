# aif scene random --family house --seed 8 --min-gap 0.8 --min-separation 3
# floor covered 0.0852; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.28, height: 10.64, wall_thickness: 0.1, wall_height: 0.5}
home: [7.193, 5.202]
object: [1.44, 6.222]
obstacles:
  - {center: [3.207, 0.678], size: [0.118, 1.436], height: 0.5, yaw_deg: 0.0}
  - {center: [3.207, 5.279], size: [0.118, 6.022], height: 0.5, yaw_deg: 0.0}
  - {center: [3.207, 9.916], size: [0.118, 1.528], height: 0.5, yaw_deg: 0.0}
  - {center: [5.947, 0.516], size: [0.118, 1.112], height: 0.5, yaw_deg: 0.0}
  - {center: [5.947, 3.891], size: [0.118, 4.102], height: 0.5, yaw_deg: 0.0}
  - {center: [5.947, 7.28], size: [0.118, 1.172], height: 0.5, yaw_deg: 0.0}
  - {center: [5.947, 9.668], size: [0.118, 2.024], height: 0.5, yaw_deg: 0.0}
  - {center: [0.384, 3.75], size: [0.848, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [2.67, 3.75], size: [2.144, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [5.619, 3.75], size: [2.05, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [8.369, 3.75], size: [1.902, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [0.218, 7.188], size: [0.516, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [2.906, 7.188], size: [3.04, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [7.299, 7.188], size: [4.042, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [0.733, 2.244], size: [1.466, 0.608], height: 0.84, yaw_deg: 0.0}
  - {center: [4.607, 1.542], size: [0.874, 0.796], height: 0.46, yaw_deg: 79.1}
  - {center: [7.828, 1.524], size: [0.532, 1.012], height: 0.88, yaw_deg: 50.5}
  - {center: [0.275, 5.175], size: [0.55, 0.716], height: 0.74, yaw_deg: 0.0}
  - {center: [4.572, 5.529], size: [0.51, 0.99], height: 0.8, yaw_deg: 170.1}
  - {center: [0.579, 9.436], size: [1.158, 0.434], height: 0.59, yaw_deg: 0.0}
  - {center: [4.59, 10.364], size: [0.734, 0.552], height: 0.69, yaw_deg: 0.0}
  - {center: [7.661, 10.293], size: [1.252, 0.694], height: 0.81, yaw_deg: 0.0}
