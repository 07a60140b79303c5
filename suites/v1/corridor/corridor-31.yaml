# aif scene random --family corridor --seed 31 --min-gap 0.8 --min-separation 3
# floor covered 0.0556; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.636, height: 9.28, wall_thickness: 0.1, wall_height: 0.5}
home: [2.006, 0.536]
object: [2.038, 8.304]
obstacles:
  - {center: [1.329, 0.317], size: [0.102, 0.714], height: 0.5, yaw_deg: 0.0}
  - {center: [1.329, 2.139], size: [0.102, 1.146], height: 0.5, yaw_deg: 0.0}
  - {center: [1.329, 4.191], size: [0.102, 1.002], height: 0.5, yaw_deg: 0.0}
  - {center: [1.329, 5.948], size: [0.102, 0.624], height: 0.5, yaw_deg: 0.0}
  - {center: [1.329, 7.604], size: [0.102, 0.864], height: 0.5, yaw_deg: 0.0}
  - {center: [1.329, 9.1], size: [0.102, 0.44], height: 0.5, yaw_deg: 0.0}
  - {center: [2.679, 0.132], size: [0.102, 0.344], height: 0.5, yaw_deg: 0.0}
  - {center: [2.679, 1.777], size: [0.102, 1.21], height: 0.5, yaw_deg: 0.0}
  - {center: [2.679, 3.754], size: [0.102, 1.1], height: 0.5, yaw_deg: 0.0}
  - {center: [2.679, 5.505], size: [0.102, 0.722], height: 0.5, yaw_deg: 0.0}
  - {center: [2.679, 7.356], size: [0.102, 1.116], height: 0.5, yaw_deg: 0.0}
  - {center: [2.679, 9.103], size: [0.102, 0.434], height: 0.5, yaw_deg: 0.0}
  - {center: [0.67, 1.914], size: [1.42, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.67, 4.06], size: [1.42, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.67, 5.9239999999999995], size: [1.42, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.67, 7.64], size: [1.42, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.152, 1.802], size: [1.048, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.152, 3.4939999999999998], size: [1.048, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.152, 5.555999999999999], size: [1.048, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.152, 7.357999999999999], size: [1.048, 0.102], height: 0.5, yaw_deg: 0.0}
