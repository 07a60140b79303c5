# aif scene random --family divider --seed 43 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0709; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.926, 5.067]
object: [3.059, 0.783]
obstacles:
  - {center: [2.15, 3.177], size: [4.38, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [5.688, 3.177], size: [0.704, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [5.463, 1.28], size: [1.074, 0.624], height: 0.41, yaw_deg: 0.0}
  - {center: [0.457, 1.311], size: [0.914, 0.756], height: 0.48, yaw_deg: 0.0}
  - {center: [4.469, 5.372], size: [0.538, 1.256], height: 0.88, yaw_deg: 0.0}
