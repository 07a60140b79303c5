# aif scene random --family divider --seed 29 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0706; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.418, 0.6]
object: [2.456, 4.326]
obstacles:
  - {center: [0.883, 2.947], size: [1.846, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [4.388, 2.947], size: [3.304, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [5.402, 1.346], size: [1.196, 0.532], height: 0.74, yaw_deg: 0.0}
  - {center: [2.638, 1.447], size: [1.124, 0.436], height: 0.59, yaw_deg: 35.7}
  - {center: [3.926, 5.428], size: [0.536, 1.144], height: 0.43, yaw_deg: 0.0}
  - {center: [5.804, 4.316], size: [0.392, 0.956], height: 0.78, yaw_deg: 0.0}
