# aif scene random --family divider --seed 11 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0367; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.677, 1.233]
object: [5.25, 5.242]
obstacles:
  - {center: [0.919, 3.522], size: [1.918, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [4.448, 3.522], size: [3.184, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [5.779, 1.299], size: [0.442, 0.844], height: 0.88, yaw_deg: 0.0}
  - {center: [1.17, 5.538], size: [0.38, 0.924], height: 0.85, yaw_deg: 0.0}
