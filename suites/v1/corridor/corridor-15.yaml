# aif scene random --family corridor --seed 15 --min-gap 0.8 --min-separation 3
# floor covered 0.0473; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.406, height: 9.62, wall_thickness: 0.1, wall_height: 0.5}
home: [1.773, 0.816]
object: [1.774, 9.005]
obstacles:
  - {center: [1.226, 0.2], size: [0.088, 0.48], height: 0.5, yaw_deg: 0.0}
  - {center: [1.226, 2.049], size: [0.088, 1.398], height: 0.5, yaw_deg: 0.0}
  - {center: [1.226, 4.216], size: [0.088, 1.212], height: 0.5, yaw_deg: 0.0}
  - {center: [1.226, 6.662], size: [0.088, 1.932], height: 0.5, yaw_deg: 0.0}
  - {center: [1.226, 9.121], size: [0.088, 1.078], height: 0.5, yaw_deg: 0.0}
  - {center: [2.328, 0.389], size: [0.088, 0.858], height: 0.5, yaw_deg: 0.0}
  - {center: [2.328, 2.373], size: [0.088, 1.17], height: 0.5, yaw_deg: 0.0}
  - {center: [2.328, 4.165], size: [0.088, 0.794], height: 0.5, yaw_deg: 0.0}
  - {center: [2.328, 6.024], size: [0.088, 1.152], height: 0.5, yaw_deg: 0.0}
  - {center: [2.328, 8.021], size: [0.088, 0.91], height: 0.5, yaw_deg: 0.0}
  - {center: [2.328, 9.509], size: [0.088, 0.302], height: 0.5, yaw_deg: 0.0}
  - {center: [0.615, 2.216], size: [1.31, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [0.615, 4.216], size: [1.31, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [0.615, 6.316000000000001], size: [1.31, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.865, 2.356], size: [1.162, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.865, 4.072], size: [1.162, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.865, 6.186], size: [1.162, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.865, 7.9559999999999995], size: [1.162, 0.088], height: 0.5, yaw_deg: 0.0}
