# aif scene random --family corridor --seed 26 --min-gap 0.8 --min-separation 3
# floor covered 0.0590; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.656, height: 9.88, wall_thickness: 0.1, wall_height: 0.5}
home: [1.919, 0.55]
object: [1.913, 9.369]
obstacles:
  - {center: [1.273, 0.131], size: [0.114, 0.342], height: 0.5, yaw_deg: 0.0}
  - {center: [1.273, 1.836], size: [0.114, 1.164], height: 0.5, yaw_deg: 0.0}
  - {center: [1.273, 4.093], size: [0.114, 1.514], height: 0.5, yaw_deg: 0.0}
  - {center: [1.273, 7.102], size: [0.114, 2.644], height: 0.5, yaw_deg: 0.0}
  - {center: [1.273, 9.588], size: [0.114, 0.664], height: 0.5, yaw_deg: 0.0}
  - {center: [2.685, 0.323], size: [0.114, 0.726], height: 0.5, yaw_deg: 0.0}
  - {center: [2.685, 2.137], size: [0.114, 1.238], height: 0.5, yaw_deg: 0.0}
  - {center: [2.685, 4.266], size: [0.114, 1.34], height: 0.5, yaw_deg: 0.0}
  - {center: [2.685, 6.298], size: [0.114, 1.096], height: 0.5, yaw_deg: 0.0}
  - {center: [2.685, 8.141], size: [0.114, 0.89], height: 0.5, yaw_deg: 0.0}
  - {center: [2.685, 9.744], size: [0.114, 0.352], height: 0.5, yaw_deg: 0.0}
  - {center: [0.645, 1.948], size: [1.37, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [0.645, 4.302], size: [1.37, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [0.645, 6.209999999999999], size: [1.37, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [3.162, 1.976], size: [1.068, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [3.162, 4.184], size: [1.068, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [3.162, 6.3420000000000005], size: [1.068, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [3.162, 8.236], size: [1.068, 0.114], height: 0.5, yaw_deg: 0.0}
