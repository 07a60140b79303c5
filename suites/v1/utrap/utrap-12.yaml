# aif scene random --family utrap --seed 12 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0365; 8 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.62, 4.418]
object: [2.537, 0.805]
obstacles:
  - {center: [2.656, 2.006], size: [0.104, 2.256], height: 0.5, yaw_deg: 106.7}
  - {center: [1.423, 2.373], size: [1.412, 0.104], height: 0.5, yaw_deg: 106.7}
  - {center: [3.484, 2.991], size: [1.412, 0.104], height: 0.5, yaw_deg: 106.7}
  - {center: [4.82, 0.312], size: [0.45, 0.624], height: 0.76, yaw_deg: 0.0}
  - {center: [3.328, 5.382], size: [0.42, 1.236], height: 0.75, yaw_deg: 0.0}
