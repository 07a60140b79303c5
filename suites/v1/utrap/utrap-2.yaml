# aif scene random --family utrap --seed 2 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0352; 16 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.168, 3.812]
object: [3.78, 1.199]
obstacles:
  - {center: [3.305, 2.031], size: [0.136, 2.096], height: 0.5, yaw_deg: 134.3}
  - {center: [2.028, 1.935], size: [1.646, 0.136], height: 0.5, yaw_deg: 134.3}
  - {center: [3.431, 3.304], size: [1.646, 0.136], height: 0.5, yaw_deg: 134.3}
  - {center: [0.232, 2.78], size: [0.464, 1.212], height: 0.66, yaw_deg: 0.0}
