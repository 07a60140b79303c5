# aif scene random --family narrow-door --seed 21 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0621; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.596, 3.955]
object: [1.007, 4.039]
obstacles:
  - {center: [3.123, 1.623], size: [0.112, 3.326], height: 0.5, yaw_deg: 0.0}
  - {center: [3.123, 4.994], size: [0.112, 2.092], height: 0.5, yaw_deg: 0.0}
  - {center: [1.786, 3.133], size: [0.814, 0.592], height: 0.64, yaw_deg: 109.1}
  - {center: [5.35, 2.123], size: [1.3, 0.526], height: 0.74, yaw_deg: 0.0}
  - {center: [4.598, 5.744], size: [0.85, 0.512], height: 0.79, yaw_deg: 0.0}
