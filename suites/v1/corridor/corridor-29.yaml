# aif scene random --family corridor --seed 29 --min-gap 0.8 --min-separation 3
# floor covered 0.0541; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.478, height: 8.04, wall_thickness: 0.1, wall_height: 0.5}
home: [1.697, 7.37]
object: [1.72, 0.97]
obstacles:
  - {center: [1.129, 0.394], size: [0.094, 0.868], height: 0.5, yaw_deg: 0.0}
  - {center: [1.129, 2.094], size: [0.094, 0.744], height: 0.5, yaw_deg: 0.0}
  - {center: [1.129, 3.777], size: [0.094, 0.774], height: 0.5, yaw_deg: 0.0}
  - {center: [1.129, 5.491], size: [0.094, 0.77], height: 0.5, yaw_deg: 0.0}
  - {center: [1.129, 7.454], size: [0.094, 1.252], height: 0.5, yaw_deg: 0.0}
  - {center: [2.269, 0.36], size: [0.094, 0.8], height: 0.5, yaw_deg: 0.0}
  - {center: [2.269, 2.292], size: [0.094, 1.128], height: 0.5, yaw_deg: 0.0}
  - {center: [2.269, 4.257], size: [0.094, 0.942], height: 0.5, yaw_deg: 0.0}
  - {center: [2.269, 6.079], size: [0.094, 0.85], height: 0.5, yaw_deg: 0.0}
  - {center: [2.269, 7.745], size: [0.094, 0.67], height: 0.5, yaw_deg: 0.0}
  - {center: [0.568, 2.066], size: [1.216, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [0.568, 3.7079999999999997], size: [1.216, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [0.568, 5.622], size: [1.216, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [2.87, 2.054], size: [1.296, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [2.87, 4.284], size: [1.296, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [2.87, 6.228], size: [1.296, 0.094], height: 0.5, yaw_deg: 0.0}
