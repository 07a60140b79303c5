# aif scene random --family narrow-door --seed 42 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0574; 3 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.993, 4.803]
object: [4.566, 1.664]
obstacles:
  - {center: [2.328, 2.608], size: [4.736, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [5.717, 2.608], size: [0.646, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [4.115, 0.358], size: [0.62, 0.716], height: 0.9, yaw_deg: 0.0}
  - {center: [0.49, 4.665], size: [0.98, 0.448], height: 0.63, yaw_deg: 0.0}
  - {center: [3.42, 4.237], size: [0.728, 0.902], height: 0.68, yaw_deg: 33.8}
