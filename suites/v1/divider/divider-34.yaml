# aif scene random --family divider --seed 34 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0513; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.205, 0.644]
object: [3.982, 3.943]
obstacles:
  - {center: [2.926, 0.591], size: [0.112, 1.262], height: 0.5, yaw_deg: 0.0}
  - {center: [2.926, 4.11], size: [0.112, 3.86], height: 0.5, yaw_deg: 0.0}
  - {center: [1.469, 5.488], size: [0.374, 1.024], height: 0.87, yaw_deg: 0.0}
  - {center: [0.519, 3.057], size: [1.038, 0.378], height: 0.78, yaw_deg: 0.0}
  - {center: [5.715, 2.184], size: [0.57, 0.994], height: 0.56, yaw_deg: 0.0}
