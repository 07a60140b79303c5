# aif scene random --family divider --seed 3 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0534; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.079, 1.853]
object: [1.277, 5.278]
obstacles:
  - {center: [0.695, 2.437], size: [1.47, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [4.183, 2.437], size: [3.714, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [2.207, 0.347], size: [0.514, 0.694], height: 0.41, yaw_deg: 0.0}
  - {center: [4.206, 0.634], size: [0.484, 1.268], height: 0.43, yaw_deg: 0.0}
  - {center: [4.306, 4.191], size: [0.616, 0.718], height: 0.83, yaw_deg: 111.3}
