# aif scene random --family utrap --seed 30 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0240; 17 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.257, 3.702]
object: [0.831, 1.279]
obstacles:
  - {center: [1.839, 2.019], size: [0.092, 2.036], height: 0.5, yaw_deg: 27.9}
  - {center: [2.057, 3.234], size: [1.522, 0.092], height: 0.5, yaw_deg: 27.9}
  - {center: [2.967, 1.516], size: [1.522, 0.092], height: 0.5, yaw_deg: 27.9}
  - {center: [5.655, 2.988], size: [0.69, 0.566], height: 0.7, yaw_deg: 0.0}
