# aif scene random --family utrap --seed 46 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0461; 10 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.059, 0.997]
object: [4.102, 3.651]
obstacles:
  - {center: [3.063, 2.904], size: [0.132, 2.238], height: 0.5, yaw_deg: -128.5}
  - {center: [3.341, 1.561], size: [1.756, 0.132], height: 0.5, yaw_deg: -128.5}
  - {center: [1.692, 2.872], size: [1.756, 0.132], height: 0.5, yaw_deg: -128.5}
  - {center: [4.8, 0.528], size: [0.512, 1.056], height: 0.54, yaw_deg: 0.0}
  - {center: [5.817, 2.411], size: [0.366, 1.038], height: 0.87, yaw_deg: 0.0}
