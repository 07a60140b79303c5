# aif scene random --family divider --seed 22 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0702; 3 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.115, 4.022]
object: [3.602, 1.858]
obstacles:
  - {center: [2.719, 0.181], size: [0.106, 0.442], height: 0.5, yaw_deg: 0.0}
  - {center: [2.719, 3.696], size: [0.106, 4.688], height: 0.5, yaw_deg: 0.0}
  - {center: [0.29, 1.609], size: [0.58, 1.036], height: 0.85, yaw_deg: 0.0}
  - {center: [0.245, 4.289], size: [0.49, 1.32], height: 0.68, yaw_deg: 0.0}
  - {center: [4.441, 5.763], size: [1.384, 0.474], height: 0.66, yaw_deg: 0.0}
