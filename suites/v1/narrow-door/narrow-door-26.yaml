# aif scene random --family narrow-door --seed 26 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0539; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.497, 5.214]
object: [4.516, 4.718]
obstacles:
  - {center: [3.348, 2.077], size: [0.11, 4.234], height: 0.5, yaw_deg: 0.0}
  - {center: [3.348, 5.419], size: [0.11, 1.242], height: 0.5, yaw_deg: 0.0}
  - {center: [1.961, 1.49], size: [0.798, 0.366], height: 0.52, yaw_deg: 12.6}
  - {center: [4.585, 0.61], size: [0.542, 1.22], height: 0.49, yaw_deg: 0.0}
  - {center: [5.549, 2.893], size: [0.902, 0.502], height: 0.67, yaw_deg: 0.0}
