# aif scene random --family house --seed 40 --min-gap 0.8 --min-separation 3
# floor covered 0.0832; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.12, height: 10.04, wall_thickness: 0.1, wall_height: 0.5}
home: [5.65, 4.313]
object: [2.192, 8.125]
obstacles:
  - {center: [3.194, 0.43], size: [0.1, 0.94], height: 0.5, yaw_deg: 0.0}
  - {center: [3.194, 3.618], size: [0.1, 3.444], height: 0.5, yaw_deg: 0.0}
  - {center: [3.194, 6.757], size: [0.1, 1.138], height: 0.5, yaw_deg: 0.0}
  - {center: [3.194, 9.112], size: [0.1, 1.936], height: 0.5, yaw_deg: 0.0}
  - {center: [6.835, 0.766], size: [0.1, 1.612], height: 0.5, yaw_deg: 0.0}
  - {center: [6.835, 3.859], size: [0.1, 2.87], height: 0.5, yaw_deg: 0.0}
  - {center: [6.835, 7.223], size: [0.1, 2.13], height: 0.5, yaw_deg: 0.0}
  - {center: [6.835, 9.621], size: [0.1, 0.918], height: 0.5, yaw_deg: 0.0}
  - {center: [0.656, 3.312], size: [1.392, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.094, 3.312], size: [1.588, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [6.7, 3.312], size: [3.648, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [9.787, 3.312], size: [0.746, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.828, 6.586], size: [7.736, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [9.375, 6.586], size: [1.57, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [1.402, 0.64], size: [0.576, 1.28], height: 0.75, yaw_deg: 0.0}
  - {center: [9.736, 1.564], size: [0.768, 1.158], height: 0.7, yaw_deg: 0.0}
  - {center: [8.057, 1.949], size: [0.818, 0.552], height: 0.68, yaw_deg: 90.1}
  - {center: [0.686, 4.425], size: [1.372, 0.476], height: 0.42, yaw_deg: 0.0}
  - {center: [5.21, 5.284], size: [1.29, 0.476], height: 0.46, yaw_deg: 167.7}
  - {center: [9.832, 5.15], size: [0.576, 0.592], height: 0.45, yaw_deg: 0.0}
  - {center: [5.259, 8.63], size: [0.912, 0.524], height: 0.81, yaw_deg: 58.0}
  - {center: [8.768, 9.613], size: [0.998, 0.854], height: 0.67, yaw_deg: 0.0}
  - {center: [8.399, 7.931], size: [0.652, 0.5], height: 0.81, yaw_deg: 95.5}
