# aif scene random --family corridor --seed 7 --min-gap 0.8 --min-separation 3
# floor covered 0.0564; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.48, height: 9.56, wall_thickness: 0.1, wall_height: 0.5}
home: [1.639, 8.868]
object: [1.602, 0.872]
obstacles:
  - {center: [1.036, 0.227], size: [0.1, 0.534], height: 0.5, yaw_deg: 0.0}
  - {center: [1.036, 1.931], size: [0.1, 1.262], height: 0.5, yaw_deg: 0.0}
  - {center: [1.036, 3.799], size: [0.1, 0.818], height: 0.5, yaw_deg: 0.0}
  - {center: [1.036, 5.513], size: [0.1, 0.742], height: 0.5, yaw_deg: 0.0}
  - {center: [1.036, 7.416], size: [0.1, 1.088], height: 0.5, yaw_deg: 0.0}
  - {center: [1.036, 9.252], size: [0.1, 0.696], height: 0.5, yaw_deg: 0.0}
  - {center: [2.21, 0.209], size: [0.1, 0.498], height: 0.5, yaw_deg: 0.0}
  - {center: [2.21, 2.214], size: [0.1, 1.88], height: 0.5, yaw_deg: 0.0}
  - {center: [2.21, 4.309], size: [0.1, 0.642], height: 0.5, yaw_deg: 0.0}
  - {center: [2.21, 6.652], size: [0.1, 2.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.21, 9.07], size: [0.1, 1.06], height: 0.5, yaw_deg: 0.0}
  - {center: [0.523, 1.902], size: [1.126, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [0.523, 3.69], size: [1.126, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [0.523, 5.63], size: [1.126, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [0.523, 7.382], size: [1.126, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [2.84, 1.936], size: [1.36, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [2.84, 4.274], size: [1.36, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [2.84, 6.03], size: [1.36, 0.1], height: 0.5, yaw_deg: 0.0}
