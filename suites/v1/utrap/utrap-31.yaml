# aif scene random --family utrap --seed 31 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0402; 6 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.054, 3.931]
object: [5.403, 3.671]
obstacles:
  - {center: [4.161, 4.017], size: [0.108, 1.842], height: 0.5, yaw_deg: 177.4}
  - {center: [3.271, 3.19], size: [1.704, 0.108], height: 0.5, yaw_deg: 177.4}
  - {center: [3.349, 4.922], size: [1.704, 0.108], height: 0.5, yaw_deg: 177.4}
  - {center: [1.409, 2.133], size: [0.932, 0.464], height: 0.8, yaw_deg: 59.0}
  - {center: [1.274, 0.37], size: [0.622, 0.74], height: 0.61, yaw_deg: 0.0}
