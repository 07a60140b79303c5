# aif scene random --family narrow-door --seed 19 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0556; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.312, 3.975]
object: [2.805, 0.677]
obstacles:
  - {center: [3.488, 0.266], size: [0.088, 0.612], height: 0.5, yaw_deg: 0.0}
  - {center: [3.488, 3.655], size: [0.088, 4.77], height: 0.5, yaw_deg: 0.0}
  - {center: [0.229, 3.844], size: [0.458, 0.816], height: 0.55, yaw_deg: 0.0}
  - {center: [1.723, 0.285], size: [0.788, 0.57], height: 0.59, yaw_deg: 0.0}
  - {center: [5.736, 2.553], size: [0.528, 1.234], height: 0.65, yaw_deg: 0.0}
