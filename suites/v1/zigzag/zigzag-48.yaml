# aif scene random --family zigzag --seed 48 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0369; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.806, 2.74]
object: [5.424, 3.562]
obstacles:
  - {center: [1.457, 3.505], size: [0.092, 5.07], height: 0.5, yaw_deg: 0.0}
  - {center: [2.99, 2.523], size: [0.092, 5.126], height: 0.5, yaw_deg: 0.0}
  - {center: [4.617, 3.422], size: [0.092, 5.236], height: 0.5, yaw_deg: 0.0}
