# aif scene random --family utrap --seed 8 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0379; 13 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.761, 5.15]
object: [1.857, 1.327]
obstacles:
  - {center: [2.354, 2.548], size: [0.084, 2.228], height: 0.5, yaw_deg: 81.6}
  - {center: [1.402, 3.44], size: [1.486, 0.084], height: 0.5, yaw_deg: 81.6}
  - {center: [3.523, 3.127], size: [1.486, 0.084], height: 0.5, yaw_deg: 81.6}
  - {center: [1.536, 5.692], size: [0.554, 0.616], height: 0.87, yaw_deg: 0.0}
  - {center: [5.511, 4.481], size: [0.978, 0.602], height: 0.58, yaw_deg: 0.0}
