# aif scene random --family narrow-door --seed 36 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0712; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.302, 3.493]
object: [5.421, 1.064]
obstacles:
  - {center: [1.296, 2.409], size: [2.672, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [4.67, 2.409], size: [2.74, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [2.733, 0.53], size: [0.47, 1.06], height: 0.44, yaw_deg: 0.0}
  - {center: [0.488, 1.149], size: [0.976, 0.654], height: 0.43, yaw_deg: 0.0}
  - {center: [3.046, 4.626], size: [1.15, 0.472], height: 0.63, yaw_deg: 9.0}
  - {center: [5.801, 4.594], size: [0.398, 0.872], height: 0.67, yaw_deg: 0.0}
