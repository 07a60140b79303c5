# aif scene random --family corridor --seed 22 --min-gap 0.8 --min-separation 3
# floor covered 0.0470; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.92, height: 3.662, wall_thickness: 0.1, wall_height: 0.5}
home: [9.059, 1.774]
object: [0.505, 1.843]
obstacles:
  - {center: [0.564, 1.139], size: [1.208, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [2.505, 1.139], size: [0.994, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [4.149, 1.139], size: [0.582, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [5.972, 1.139], size: [1.288, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [8.154, 1.139], size: [1.096, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [9.775, 1.139], size: [0.37, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [0.372, 2.483], size: [0.824, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [2.082, 2.483], size: [0.848, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [4.108, 2.483], size: [1.544, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [6.146, 2.483], size: [0.896, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [7.862, 2.483], size: [0.78, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [9.59, 2.483], size: [0.74, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [2.288, 0.572], size: [0.09, 1.224], height: 0.5, yaw_deg: 0.0}
  - {center: [4.109999999999999, 0.572], size: [0.09, 1.224], height: 0.5, yaw_deg: 0.0}
  - {center: [6.27, 0.572], size: [0.09, 1.224], height: 0.5, yaw_deg: 0.0}
  - {center: [8.106, 0.572], size: [0.09, 1.224], height: 0.5, yaw_deg: 0.0}
  - {center: [2.128, 3.07], size: [0.09, 1.264], height: 0.5, yaw_deg: 0.0}
  - {center: [3.9400000000000004, 3.07], size: [0.09, 1.264], height: 0.5, yaw_deg: 0.0}
  - {center: [6.140000000000001, 3.07], size: [0.09, 1.264], height: 0.5, yaw_deg: 0.0}
  - {center: [7.74, 3.07], size: [0.09, 1.264], height: 0.5, yaw_deg: 0.0}
