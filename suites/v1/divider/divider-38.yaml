# aif scene random --family divider --seed 38 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0617; 3 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.325, 1.933]
object: [1.544, 3.122]
obstacles:
  - {center: [3.392, 1.675], size: [0.1, 3.43], height: 0.5, yaw_deg: 0.0}
  - {center: [3.392, 5.21], size: [0.1, 1.66], height: 0.5, yaw_deg: 0.0}
  - {center: [0.37, 3.819], size: [0.74, 0.932], height: 0.8, yaw_deg: 0.0}
  - {center: [1.773, 0.233], size: [1.168, 0.466], height: 0.54, yaw_deg: 0.0}
  - {center: [5.409, 4.469], size: [1.182, 0.416], height: 0.78, yaw_deg: 0.0}
