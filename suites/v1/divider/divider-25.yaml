# aif scene random --family divider --seed 25 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0688; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.154, 2.157]
object: [2.344, 5.285]
obstacles:
  - {center: [0.972, 3.047], size: [2.024, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [4.431, 3.047], size: [3.218, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [2.429, 1.401], size: [1.078, 0.38], height: 0.72, yaw_deg: 80.3}
  - {center: [5.569, 1.252], size: [0.862, 0.724], height: 0.71, yaw_deg: 0.0}
  - {center: [4.223, 5.785], size: [0.766, 0.43], height: 0.86, yaw_deg: 0.0}
  - {center: [5.432, 4.34], size: [1.136, 0.588], height: 0.89, yaw_deg: 0.0}
