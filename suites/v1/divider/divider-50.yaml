# aif scene random --family divider --seed 50 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0375; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.047, 4.834]
object: [1.102, 0.861]
obstacles:
  - {center: [2.501, 1.791], size: [0.088, 3.662], height: 0.5, yaw_deg: 0.0}
  - {center: [2.501, 5.265], size: [0.088, 1.55], height: 0.5, yaw_deg: 0.0}
  - {center: [1.23, 5.522], size: [0.68, 0.956], height: 0.46, yaw_deg: 0.0}
  - {center: [4.039, 3.911], size: [0.48, 0.598], height: 0.6, yaw_deg: 148.0}
