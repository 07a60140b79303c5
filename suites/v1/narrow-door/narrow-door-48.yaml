# aif scene random --family narrow-door --seed 48 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0590; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.342, 3.353]
object: [2.024, 0.579]
obstacles:
  - {center: [2.768, 0.992], size: [0.11, 2.064], height: 0.5, yaw_deg: 0.0}
  - {center: [2.768, 4.363], size: [0.11, 3.354], height: 0.5, yaw_deg: 0.0}
  - {center: [0.527, 4.047], size: [1.054, 0.556], height: 0.79, yaw_deg: 0.0}
  - {center: [1.411, 5.77], size: [0.824, 0.46], height: 0.89, yaw_deg: 0.0}
  - {center: [5.694, 2.538], size: [0.612, 1.012], height: 0.52, yaw_deg: 0.0}
