# aif scene random --family utrap --seed 5 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0242; 29 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.425, 1.02]
object: [3.57, 4.519]
obstacles:
  - {center: [3.105, 3.595], size: [0.104, 2.024], height: 0.5, yaw_deg: -106.9}
  - {center: [3.757, 2.44], size: [1.832, 0.104], height: 0.5, yaw_deg: -106.9}
  - {center: [1.92, 2.998], size: [1.832, 0.104], height: 0.5, yaw_deg: -106.9}
  - {center: [5.749, 4.791], size: [0.502, 0.588], height: 0.43, yaw_deg: 0.0}
