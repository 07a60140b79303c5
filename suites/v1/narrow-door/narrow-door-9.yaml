# aif scene random --family narrow-door --seed 9 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0523; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.549, 1.762]
object: [4.977, 4.107]
obstacles:
  - {center: [0.882, 2.441], size: [1.844, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [4.253, 2.441], size: [3.574, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [1.765, 0.297], size: [1.106, 0.594], height: 0.66, yaw_deg: 0.0}
  - {center: [0.365, 3.872], size: [0.73, 0.39], height: 0.62, yaw_deg: 0.0}
  - {center: [2.174, 5.436], size: [0.47, 1.128], height: 0.69, yaw_deg: 0.0}
