# aif scene random --family corridor --seed 23 --min-gap 0.8 --min-separation 3
# floor covered 0.0524; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.72, height: 3.472, wall_thickness: 0.1, wall_height: 0.5}
home: [0.97, 1.566]
object: [8.73, 1.575]
obstacles:
  - {center: [0.184, 0.948], size: [0.448, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [1.71, 0.948], size: [0.708, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [3.733, 0.948], size: [1.442, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [5.919, 0.948], size: [1.306, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [7.891, 0.948], size: [0.674, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [9.428, 0.948], size: [0.664, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [0.218, 2.144], size: [0.516, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [1.802, 2.144], size: [0.776, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [3.59, 2.144], size: [1.108, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [5.798, 2.144], size: [1.496, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [8.651, 2.144], size: [2.218, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [1.64, 0.476], size: [0.088, 1.032], height: 0.5, yaw_deg: 0.0}
  - {center: [3.752, 0.476], size: [0.088, 1.032], height: 0.5, yaw_deg: 0.0}
  - {center: [5.978, 0.476], size: [0.088, 1.032], height: 0.5, yaw_deg: 0.0}
  - {center: [7.926, 0.476], size: [0.088, 1.032], height: 0.5, yaw_deg: 0.0}
  - {center: [1.772, 2.806], size: [0.088, 1.412], height: 0.5, yaw_deg: 0.0}
  - {center: [3.798, 2.806], size: [0.088, 1.412], height: 0.5, yaw_deg: 0.0}
  - {center: [5.9399999999999995, 2.806], size: [0.088, 1.412], height: 0.5, yaw_deg: 0.0}
