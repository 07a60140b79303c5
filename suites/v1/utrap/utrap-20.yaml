# aif scene random --family utrap --seed 20 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0458; 7 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.13, 4.263]
object: [2.785, 1.764]
obstacles:
  - {center: [3.365, 2.353], size: [0.136, 1.944], height: 0.5, yaw_deg: 38.4}
  - {center: [3.363, 3.505], size: [1.428, 0.136], height: 0.5, yaw_deg: 38.4}
  - {center: [4.486, 2.088], size: [1.428, 0.136], height: 0.5, yaw_deg: 38.4}
  - {center: [0.339, 3.535], size: [0.678, 0.776], height: 0.46, yaw_deg: 0.0}
  - {center: [3.282, 5.446], size: [0.44, 1.108], height: 0.54, yaw_deg: 0.0}
