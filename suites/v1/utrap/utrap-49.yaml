# aif scene random --family utrap --seed 49 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0257; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.396, 2.285]
object: [2.508, 5.376]
obstacles:
  - {center: [2.612, 4.525], size: [0.1, 2.466], height: 0.5, yaw_deg: -60.8}
  - {center: [3.993, 4.478], size: [1.43, 0.1], height: 0.5, yaw_deg: -60.8}
  - {center: [1.928, 3.324], size: [1.43, 0.1], height: 0.5, yaw_deg: -60.8}
  - {center: [5.777, 2.557], size: [0.446, 0.916], height: 0.54, yaw_deg: 0.0}
