# aif scene random --family zigzag --seed 36 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0341; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.266, 0.786]
object: [0.866, 5.349]
obstacles:
  - {center: [3.495, 1.498], size: [5.09, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [2.559, 2.958], size: [5.198, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [3.461, 4.645], size: [5.158, 0.08], height: 0.5, yaw_deg: 0.0}
