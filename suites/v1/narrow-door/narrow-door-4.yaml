# aif scene random --family narrow-door --seed 4 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0680; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.02, 1.464]
object: [3.141, 4.517]
obstacles:
  - {center: [0.209, 3.379], size: [0.498, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [3.582, 3.379], size: [4.916, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [0.296, 2.101], size: [0.592, 0.748], height: 0.88, yaw_deg: 0.0}
  - {center: [3.053, 0.384], size: [0.748, 0.768], height: 0.8, yaw_deg: 0.0}
  - {center: [0.495, 4.912], size: [0.99, 0.408], height: 0.72, yaw_deg: 0.0}
  - {center: [2.403, 5.719], size: [1.04, 0.562], height: 0.68, yaw_deg: 0.0}
