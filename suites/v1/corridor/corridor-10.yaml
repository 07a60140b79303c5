# aif scene random --family corridor --seed 10 --min-gap 0.8 --min-separation 3
# floor covered 0.0587; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.482, height: 8.44, wall_thickness: 0.1, wall_height: 0.5}
home: [1.637, 7.635]
object: [1.639, 0.627]
obstacles:
  - {center: [1.06, 0.145], size: [0.104, 0.37], height: 0.5, yaw_deg: 0.0}
  - {center: [1.06, 1.761], size: [0.104, 0.994], height: 0.5, yaw_deg: 0.0}
  - {center: [1.06, 3.654], size: [0.104, 1.132], height: 0.5, yaw_deg: 0.0}
  - {center: [1.06, 6.107], size: [0.104, 1.894], height: 0.5, yaw_deg: 0.0}
  - {center: [1.06, 8.228], size: [0.104, 0.504], height: 0.5, yaw_deg: 0.0}
  - {center: [2.334, 0.196], size: [0.104, 0.472], height: 0.5, yaw_deg: 0.0}
  - {center: [2.334, 1.892], size: [0.104, 1.016], height: 0.5, yaw_deg: 0.0}
  - {center: [2.334, 3.915], size: [0.104, 1.246], height: 0.5, yaw_deg: 0.0}
  - {center: [2.334, 6.118], size: [0.104, 1.476], height: 0.5, yaw_deg: 0.0}
  - {center: [2.334, 8.078], size: [0.104, 0.804], height: 0.5, yaw_deg: 0.0}
  - {center: [0.536, 1.756], size: [1.152, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [0.536, 3.7439999999999998], size: [1.152, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [0.536, 5.4479999999999995], size: [1.152, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [2.902, 2.056], size: [1.24, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [2.902, 4.016], size: [1.24, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [2.902, 5.84], size: [1.24, 0.104], height: 0.5, yaw_deg: 0.0}
