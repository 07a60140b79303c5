# aif scene random --seed 4 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1206; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.691, 0.67]
object: [4.578, 3.837]
obstacles:
  - {center: [1.592, 5.503], size: [0.848, 0.994], height: 0.61, yaw_deg: 0.0}
  - {center: [2.611, 3.332], size: [1.196, 0.688], height: 0.73, yaw_deg: 36.7}
  - {center: [3.042, 0.743], size: [0.512, 1.486], height: 0.47, yaw_deg: 0.0}
  - {center: [5.293, 4.82], size: [1.414, 0.53], height: 0.43, yaw_deg: 0.0}
  - {center: [0.275, 2.508], size: [0.55, 1.308], height: 0.83, yaw_deg: 0.0}
  - {center: [4.833, 1.824], size: [0.38, 1.108], height: 0.89, yaw_deg: 16.2}
