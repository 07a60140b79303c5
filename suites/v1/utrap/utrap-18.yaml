# aif scene random --family utrap --seed 18 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0251; 15 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.871, 1.312]
object: [3.853, 4.624]
obstacles:
  - {center: [3.759, 3.818], size: [0.084, 2.476], height: 0.5, yaw_deg: -116.3}
  - {center: [4.444, 2.504], size: [1.75, 0.084], height: 0.5, yaw_deg: -116.3}
  - {center: [2.299, 3.564], size: [1.75, 0.084], height: 0.5, yaw_deg: -116.3}
  - {center: [0.211, 4.572], size: [0.422, 0.984], height: 0.69, yaw_deg: 0.0}
