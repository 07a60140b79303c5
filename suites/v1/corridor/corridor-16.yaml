# aif scene random --family corridor --seed 16 --min-gap 0.8 --min-separation 3
# floor covered 0.0549; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.506, height: 8.74, wall_thickness: 0.1, wall_height: 0.5}
home: [1.59, 0.815]
object: [1.585, 7.925]
obstacles:
  - {center: [1.033, 0.135], size: [0.098, 0.35], height: 0.5, yaw_deg: 0.0}
  - {center: [1.033, 1.832], size: [0.098, 1.224], height: 0.5, yaw_deg: 0.0}
  - {center: [1.033, 3.952], size: [0.098, 1.324], height: 0.5, yaw_deg: 0.0}
  - {center: [1.033, 6.417], size: [0.098, 1.662], height: 0.5, yaw_deg: 0.0}
  - {center: [1.033, 8.505], size: [0.098, 0.55], height: 0.5, yaw_deg: 0.0}
  - {center: [2.171, 0.299], size: [0.098, 0.678], height: 0.5, yaw_deg: 0.0}
  - {center: [2.171, 2.115], size: [0.098, 1.33], height: 0.5, yaw_deg: 0.0}
  - {center: [2.171, 4.235], size: [0.098, 1.122], height: 0.5, yaw_deg: 0.0}
  - {center: [2.171, 6.293], size: [0.098, 1.186], height: 0.5, yaw_deg: 0.0}
  - {center: [2.171, 8.271], size: [0.098, 1.018], height: 0.5, yaw_deg: 0.0}
  - {center: [0.521, 1.952], size: [1.122, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [0.521, 4.01], size: [1.122, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [0.521, 6.102], size: [1.122, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [2.834, 2.302], size: [1.424, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [2.834, 4.494], size: [1.424, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [2.834, 6.32], size: [1.424, 0.098], height: 0.5, yaw_deg: 0.0}
