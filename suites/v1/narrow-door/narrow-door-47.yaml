# aif scene random --family narrow-door --seed 47 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0465; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.556, 5.08]
object: [0.581, 2.421]
obstacles:
  - {center: [2.758, 1.458], size: [0.086, 2.996], height: 0.5, yaw_deg: 0.0}
  - {center: [2.758, 4.8], size: [0.086, 2.48], height: 0.5, yaw_deg: 0.0}
  - {center: [1.602, 2.908], size: [0.884, 0.362], height: 0.71, yaw_deg: 85.0}
  - {center: [0.213, 4.344], size: [0.426, 0.824], height: 0.59, yaw_deg: 0.0}
  - {center: [4.148, 0.389], size: [0.748, 0.778], height: 0.5, yaw_deg: 0.0}
