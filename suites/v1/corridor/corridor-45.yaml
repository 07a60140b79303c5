# aif scene random --family corridor --seed 45 --min-gap 0.8 --min-separation 3
# floor covered 0.0557; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.8, height: 3.32, wall_thickness: 0.1, wall_height: 0.5}
home: [8.957, 1.595]
object: [0.72, 1.696]
obstacles:
  - {center: [0.199, 1.037], size: [0.478, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [1.856, 1.037], size: [0.952, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [3.613, 1.037], size: [0.694, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [5.388, 1.037], size: [1.08, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [7.453, 1.037], size: [1.226, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [9.416, 1.037], size: [0.848, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [0.172, 2.311], size: [0.424, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [1.88, 2.311], size: [1.008, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [4.041, 2.311], size: [1.654, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [6.308, 2.311], size: [0.972, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [8.101, 2.311], size: [1.006, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [9.638, 2.311], size: [0.404, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [1.648, 0.523], size: [0.098, 1.126], height: 0.5, yaw_deg: 0.0}
  - {center: [3.652, 0.523], size: [0.098, 1.126], height: 0.5, yaw_deg: 0.0}
  - {center: [5.542, 0.523], size: [0.098, 1.126], height: 0.5, yaw_deg: 0.0}
  - {center: [7.234, 0.523], size: [0.098, 1.126], height: 0.5, yaw_deg: 0.0}
  - {center: [1.922, 2.811], size: [0.098, 1.098], height: 0.5, yaw_deg: 0.0}
  - {center: [4.184, 2.811], size: [0.098, 1.098], height: 0.5, yaw_deg: 0.0}
  - {center: [6.2, 2.811], size: [0.098, 1.098], height: 0.5, yaw_deg: 0.0}
  - {center: [7.904, 2.811], size: [0.098, 1.098], height: 0.5, yaw_deg: 0.0}
