# aif scene random --family corridor --seed 17 --min-gap 0.8 --min-separation 3
# floor covered 0.0460; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.736, height: 9.1, wall_thickness: 0.1, wall_height: 0.5}
home: [1.758, 8.23]
object: [1.774, 0.689]
obstacles:
  - {center: [1.184, 0.268], size: [0.092, 0.616], height: 0.5, yaw_deg: 0.0}
  - {center: [1.184, 1.808], size: [0.092, 0.616], height: 0.5, yaw_deg: 0.0}
  - {center: [1.184, 3.455], size: [0.092, 0.862], height: 0.5, yaw_deg: 0.0}
  - {center: [1.184, 5.307], size: [0.092, 1.098], height: 0.5, yaw_deg: 0.0}
  - {center: [1.184, 7.384], size: [0.092, 1.08], height: 0.5, yaw_deg: 0.0}
  - {center: [1.184, 8.978], size: [0.092, 0.324], height: 0.5, yaw_deg: 0.0}
  - {center: [2.476, 0.158], size: [0.092, 0.396], height: 0.5, yaw_deg: 0.0}
  - {center: [2.476, 2.085], size: [0.092, 1.458], height: 0.5, yaw_deg: 0.0}
  - {center: [2.476, 4.292], size: [0.092, 1.268], height: 0.5, yaw_deg: 0.0}
  - {center: [2.476, 6.535], size: [0.092, 1.546], height: 0.5, yaw_deg: 0.0}
  - {center: [2.476, 8.719], size: [0.092, 0.842], height: 0.5, yaw_deg: 0.0}
  - {center: [0.595, 1.812], size: [1.27, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.595, 3.542], size: [1.27, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.595, 5.18], size: [1.27, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.595, 7.359999999999999], size: [1.27, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.103, 2.018], size: [1.346, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.103, 4.244], size: [1.346, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.103, 6.343999999999999], size: [1.346, 0.092], height: 0.5, yaw_deg: 0.0}
