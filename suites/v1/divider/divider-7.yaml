# aif scene random --family divider --seed 7 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0281; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.111, 1.68]
object: [4.179, 1.446]
obstacles:
  - {center: [2.658, 1.213], size: [0.088, 2.506], height: 0.5, yaw_deg: 0.0}
  - {center: [2.658, 4.733], size: [0.088, 2.614], height: 0.5, yaw_deg: 0.0}
  - {center: [1.13, 0.346], size: [0.38, 0.692], height: 0.47, yaw_deg: 0.0}
  - {center: [4.246, 5.812], size: [0.9, 0.376], height: 0.44, yaw_deg: 0.0}
