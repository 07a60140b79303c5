# aif scene random --family narrow-door --seed 13 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0477; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.127, 5.496]
object: [1.702, 0.814]
obstacles:
  - {center: [0.334, 3.119], size: [0.748, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [3.696, 3.119], size: [4.688, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [4.6, 1.49], size: [0.812, 0.344], height: 0.73, yaw_deg: 147.5}
  - {center: [2.932, 0.389], size: [0.396, 0.778], height: 0.81, yaw_deg: 0.0}
  - {center: [0.526, 4.677], size: [1.052, 0.66], height: 0.59, yaw_deg: 0.0}
