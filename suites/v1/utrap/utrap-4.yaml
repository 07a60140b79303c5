# aif scene random --family utrap --seed 4 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0462; 3 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.725, 1.105]
object: [3.048, 5.484]
obstacles:
  - {center: [2.988, 4.123], size: [0.128, 2.14], height: 0.5, yaw_deg: -106.6}
  - {center: [3.696, 2.979], size: [1.788, 0.128], height: 0.5, yaw_deg: -106.6}
  - {center: [1.768, 3.554], size: [1.788, 0.128], height: 0.5, yaw_deg: -106.6}
  - {center: [3.211, 0.259], size: [1.03, 0.518], height: 0.47, yaw_deg: 0.0}
  - {center: [0.354, 4.12], size: [0.708, 0.598], height: 0.46, yaw_deg: 0.0}
