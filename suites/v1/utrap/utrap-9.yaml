# aif scene random --family utrap --seed 9 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0257; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.97, 3.982]
object: [0.739, 1.27]
obstacles:
  - {center: [1.623, 2.199], size: [0.088, 1.806], height: 0.5, yaw_deg: 44.5}
  - {center: [1.471, 3.254], size: [1.264, 0.088], height: 0.5, yaw_deg: 44.5}
  - {center: [2.675, 2.029], size: [1.264, 0.088], height: 0.5, yaw_deg: 44.5}
  - {center: [2.01, 5.486], size: [0.552, 1.028], height: 0.66, yaw_deg: 0.0}
