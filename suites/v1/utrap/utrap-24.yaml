# aif scene random --family utrap --seed 24 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0385; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.555, 4.372]
object: [5.447, 3.556]
obstacles:
  - {center: [4.32, 3.623], size: [0.092, 1.892], height: 0.5, yaw_deg: 172.4}
  - {center: [3.531, 2.82], size: [1.352, 0.092], height: 0.5, yaw_deg: 172.4}
  - {center: [3.769, 4.604], size: [1.352, 0.092], height: 0.5, yaw_deg: 172.4}
  - {center: [2.234, 0.261], size: [0.72, 0.522], height: 0.62, yaw_deg: 0.0}
  - {center: [1.976, 5.76], size: [1.23, 0.48], height: 0.77, yaw_deg: 0.0}
