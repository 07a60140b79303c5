# aif scene random --family divider --seed 45 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0524; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.785, 3.315]
object: [4.747, 3.641]
obstacles:
  - {center: [3.492, 1.799], size: [0.108, 3.678], height: 0.5, yaw_deg: 0.0}
  - {center: [3.492, 5.306], size: [0.108, 1.468], height: 0.5, yaw_deg: 0.0}
  - {center: [0.535, 4.516], size: [1.07, 0.404], height: 0.66, yaw_deg: 0.0}
  - {center: [5.541, 2.252], size: [0.918, 0.694], height: 0.8, yaw_deg: 0.0}
  - {center: [4.864, 5.616], size: [0.41, 0.768], height: 0.5, yaw_deg: 0.0}
