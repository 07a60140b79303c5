# aif scene random --family narrow-door --seed 18 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0509; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.771, 5.333]
object: [2.58, 1.952]
obstacles:
  - {center: [0.491, 3.047], size: [1.062, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.867, 3.047], size: [4.346, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [2.878, 0.494], size: [0.352, 0.988], height: 0.86, yaw_deg: 0.0}
  - {center: [4.518, 1.489], size: [1.16, 0.52], height: 0.65, yaw_deg: 26.1}
  - {center: [1.627, 4.545], size: [0.442, 0.774], height: 0.76, yaw_deg: 91.9}
