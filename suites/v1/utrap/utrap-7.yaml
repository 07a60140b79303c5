# aif scene random --family utrap --seed 7 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0247; 11 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.741, 0.878]
object: [1.611, 4.791]
obstacles:
  - {center: [1.974, 3.634], size: [0.088, 2.322], height: 0.5, yaw_deg: -74.8}
  - {center: [3.243, 3.222], size: [1.46, 0.088], height: 0.5, yaw_deg: -74.8}
  - {center: [1.087, 2.636], size: [1.46, 0.088], height: 0.5, yaw_deg: -74.8}
  - {center: [5.534, 1.31], size: [0.932, 0.46], height: 0.56, yaw_deg: 0.0}
