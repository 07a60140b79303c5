# aif scene random --family divider --seed 2 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0415; 4 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.524, 2.643]
object: [1.358, 5.324]
obstacles:
  - {center: [2.752, 0.243], size: [0.088, 0.566], height: 0.5, yaw_deg: 0.0}
  - {center: [2.752, 3.77], size: [0.088, 4.54], height: 0.5, yaw_deg: 0.0}
  - {center: [0.193, 3.976], size: [0.386, 0.874], height: 0.77, yaw_deg: 0.0}
  - {center: [1.205, 0.229], size: [0.802, 0.458], height: 0.87, yaw_deg: 0.0}
  - {center: [5.84, 4.39], size: [0.32, 0.892], height: 0.42, yaw_deg: 0.0}
