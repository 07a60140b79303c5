# aif scene random --family utrap --seed 15 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0254; 7 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.936, 5.276]
object: [4.222, 1.481]
obstacles:
  - {center: [3.556, 2.552], size: [0.088, 2.54], height: 0.5, yaw_deg: 100.4}
  - {center: [2.217, 3.056], size: [1.474, 0.088], height: 0.5, yaw_deg: 100.4}
  - {center: [4.629, 3.499], size: [1.474, 0.088], height: 0.5, yaw_deg: 100.4}
  - {center: [5.785, 1.422], size: [0.43, 0.99], height: 0.89, yaw_deg: 0.0}
