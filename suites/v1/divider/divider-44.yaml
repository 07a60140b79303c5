# aif scene random --family divider --seed 44 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0621; 4 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.64, 2.044]
object: [0.93, 5.258]
obstacles:
  - {center: [1.078, 3.367], size: [2.236, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [4.558, 3.367], size: [2.964, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [4.322, 1.334], size: [0.972, 0.424], height: 0.67, yaw_deg: 55.2}
  - {center: [0.491, 2.16], size: [0.982, 0.51], height: 0.76, yaw_deg: 0.0}
  - {center: [5.554, 4.408], size: [0.892, 0.384], height: 0.71, yaw_deg: 0.0}
  - {center: [2.707, 5.538], size: [0.494, 0.924], height: 0.8, yaw_deg: 0.0}
