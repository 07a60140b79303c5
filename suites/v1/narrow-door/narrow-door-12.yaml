# aif scene random --family narrow-door --seed 12 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0723; 4 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.801, 1.149]
object: [2.663, 5.494]
obstacles:
  - {center: [0.939, 2.977], size: [1.958, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [4.286, 2.977], size: [3.508, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [4.838, 0.576], size: [0.396, 1.152], height: 0.87, yaw_deg: 0.0}
  - {center: [2.973, 1.275], size: [0.45, 1.324], height: 0.75, yaw_deg: 71.8}
  - {center: [5.827, 4.383], size: [0.346, 0.776], height: 0.5, yaw_deg: 0.0}
  - {center: [0.306, 4.589], size: [0.612, 1.032], height: 0.69, yaw_deg: 0.0}
