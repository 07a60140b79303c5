# aif scene random --family corridor --seed 14 --min-gap 0.8 --min-separation 3
# floor covered 0.0463; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.84, height: 8.62, wall_thickness: 0.1, wall_height: 0.5}
home: [1.834, 0.527]
object: [1.942, 7.974]
obstacles:
  - {center: [1.124, 0.261], size: [0.092, 0.602], height: 0.5, yaw_deg: 0.0}
  - {center: [1.124, 1.985], size: [0.092, 0.934], height: 0.5, yaw_deg: 0.0}
  - {center: [1.124, 4.066], size: [0.092, 1.556], height: 0.5, yaw_deg: 0.0}
  - {center: [1.124, 6.44], size: [0.092, 1.284], height: 0.5, yaw_deg: 0.0}
  - {center: [1.124, 8.29], size: [0.092, 0.74], height: 0.5, yaw_deg: 0.0}
  - {center: [2.542, 0.145], size: [0.092, 0.37], height: 0.5, yaw_deg: 0.0}
  - {center: [2.542, 1.689], size: [0.092, 0.73], height: 0.5, yaw_deg: 0.0}
  - {center: [2.542, 3.45], size: [0.092, 0.884], height: 0.5, yaw_deg: 0.0}
  - {center: [2.542, 5.52], size: [0.092, 1.372], height: 0.5, yaw_deg: 0.0}
  - {center: [2.542, 7.865], size: [0.092, 1.59], height: 0.5, yaw_deg: 0.0}
  - {center: [0.565, 2.178], size: [1.21, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.565, 3.82], size: [1.21, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.565, 6.058], size: [1.21, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.188, 1.63], size: [1.384, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.188, 3.3739999999999997], size: [1.384, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.188, 5.504], size: [1.384, 0.092], height: 0.5, yaw_deg: 0.0}
