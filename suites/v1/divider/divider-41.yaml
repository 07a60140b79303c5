# aif scene random --family divider --seed 41 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0445; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.858, 0.589]
object: [4.806, 2.105]
obstacles:
  - {center: [3.496, 2.035], size: [0.118, 4.15], height: 0.5, yaw_deg: 0.0}
  - {center: [3.496, 5.492], size: [0.118, 1.096], height: 0.5, yaw_deg: 0.0}
  - {center: [1.401, 3.496], size: [0.848, 0.384], height: 0.43, yaw_deg: 141.0}
  - {center: [5.663, 4.197], size: [0.674, 0.398], height: 0.46, yaw_deg: 0.0}
  - {center: [4.793, 5.763], size: [0.798, 0.474], height: 0.43, yaw_deg: 0.0}
