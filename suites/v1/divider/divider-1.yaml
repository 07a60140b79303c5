# aif scene random --family divider --seed 1 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0631; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.676, 0.643]
object: [4.817, 5.017]
obstacles:
  - {center: [0.669, 3.262], size: [1.418, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [4.171, 3.262], size: [3.738, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [3.685, 0.351], size: [0.636, 0.702], height: 0.81, yaw_deg: 0.0}
  - {center: [0.32, 1.813], size: [0.64, 0.616], height: 0.75, yaw_deg: 0.0}
  - {center: [3.586, 5.753], size: [1.174, 0.494], height: 0.43, yaw_deg: 0.0}
  - {center: [0.25, 4.562], size: [0.5, 0.862], height: 0.72, yaw_deg: 0.0}
