# aif scene random --family narrow-door --seed 30 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0499; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.418, 1.025]
object: [4.04, 5.1]
obstacles:
  - {center: [1.391, 3.105], size: [2.862, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [4.779, 3.105], size: [2.522, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [0.19, 1.703], size: [0.38, 0.662], height: 0.79, yaw_deg: 0.0}
  - {center: [2.457, 5.763], size: [1.318, 0.474], height: 0.7, yaw_deg: 0.0}
  - {center: [0.428, 4.278], size: [0.856, 0.308], height: 0.51, yaw_deg: 0.0}
