# aif scene random --family divider --seed 21 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0644; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.259, 4.924]
object: [5.453, 4.455]
obstacles:
  - {center: [2.624, 1.538], size: [0.1, 3.156], height: 0.5, yaw_deg: 0.0}
  - {center: [2.624, 5.026], size: [0.1, 2.028], height: 0.5, yaw_deg: 0.0}
  - {center: [0.259, 2.298], size: [0.518, 0.926], height: 0.45, yaw_deg: 0.0}
  - {center: [4.79, 0.652], size: [0.498, 1.304], height: 0.61, yaw_deg: 0.0}
  - {center: [4.103, 5.498], size: [0.668, 1.004], height: 0.51, yaw_deg: 0.0}
