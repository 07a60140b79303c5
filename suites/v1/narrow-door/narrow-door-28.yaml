# aif scene random --family narrow-door --seed 28 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0394; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.633, 4.749]
object: [1.729, 2.165]
obstacles:
  - {center: [0.897, 2.898], size: [1.874, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [4.246, 2.898], size: [3.588, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [0.491, 1.371], size: [0.982, 0.594], height: 0.59, yaw_deg: 0.0}
  - {center: [1.744, 5.792], size: [1.01, 0.416], height: 0.54, yaw_deg: 0.0}
