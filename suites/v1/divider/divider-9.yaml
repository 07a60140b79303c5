# aif scene random --family divider --seed 9 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0727; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.221, 3.916]
object: [1.014, 4.601]
obstacles:
  - {center: [2.917, 1.539], size: [0.116, 3.158], height: 0.5, yaw_deg: 0.0}
  - {center: [2.917, 5.031], size: [0.116, 2.018], height: 0.5, yaw_deg: 0.0}
  - {center: [1.468, 3.652], size: [0.732, 0.538], height: 0.69, yaw_deg: 100.1}
  - {center: [1.444, 0.453], size: [0.754, 0.906], height: 0.81, yaw_deg: 0.0}
  - {center: [4.312, 0.412], size: [0.534, 0.824], height: 0.49, yaw_deg: 0.0}
  - {center: [4.691, 5.687], size: [0.788, 0.626], height: 0.65, yaw_deg: 0.0}
