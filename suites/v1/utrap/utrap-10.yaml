# aif scene random --family utrap --seed 10 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0328; 12 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.123, 3.571]
object: [5.082, 2.895]
obstacles:
  - {center: [4.176, 3.319], size: [0.104, 2.55], height: 0.5, yaw_deg: -175.6}
  - {center: [3.4, 2.033], size: [1.746, 0.104], height: 0.5, yaw_deg: -175.6}
  - {center: [3.212, 4.471], size: [1.746, 0.104], height: 0.5, yaw_deg: -175.6}
  - {center: [4.865, 0.613], size: [0.47, 1.226], height: 0.8, yaw_deg: 0.0}
