# aif scene random --family utrap --seed 26 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0281; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.762, 1.857]
object: [4.123, 5.413]
obstacles:
  - {center: [3.782, 4.403], size: [0.124, 1.922], height: 0.5, yaw_deg: -96.9}
  - {center: [4.577, 3.492], size: [1.618, 0.124], height: 0.5, yaw_deg: -96.9}
  - {center: [2.792, 3.708], size: [1.618, 0.124], height: 0.5, yaw_deg: -96.9}
  - {center: [2.12, 5.781], size: [0.864, 0.438], height: 0.48, yaw_deg: 0.0}
