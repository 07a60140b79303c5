# aif scene random --family utrap --seed 40 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0313; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.616, 0.969]
object: [3.634, 4.695]
obstacles:
  - {center: [3.671, 3.566], size: [0.104, 2.086], height: 0.5, yaw_deg: -95.7}
  - {center: [4.58, 2.695], size: [1.552, 0.104], height: 0.5, yaw_deg: -95.7}
  - {center: [2.607, 2.892], size: [1.552, 0.104], height: 0.5, yaw_deg: -95.7}
  - {center: [5.764, 3.198], size: [0.472, 1.242], height: 0.84, yaw_deg: 0.0}
