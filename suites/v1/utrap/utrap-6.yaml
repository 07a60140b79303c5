# aif scene random --family utrap --seed 6 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0392; 10 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.944, 2.136]
object: [4.563, 2.846]
obstacles:
  - {center: [3.386, 2.969], size: [0.104, 1.94], height: 0.5, yaw_deg: -169.1}
  - {center: [2.713, 1.904], size: [1.724, 0.104], height: 0.5, yaw_deg: -169.1}
  - {center: [2.366, 3.707], size: [1.724, 0.104], height: 0.5, yaw_deg: -169.1}
  - {center: [0.492, 4.897], size: [0.984, 0.456], height: 0.58, yaw_deg: 0.0}
  - {center: [3.067, 5.677], size: [0.636, 0.646], height: 0.71, yaw_deg: 0.0}
