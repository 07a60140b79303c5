# aif scene random --family zigzag --seed 49 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0252; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.357, 0.846]
object: [4.668, 4.754]
obstacles:
  - {center: [3.481, 2.124], size: [5.118, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [2.491, 3.892], size: [5.062, 0.086], height: 0.5, yaw_deg: 0.0}
