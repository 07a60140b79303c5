# aif scene random --family utrap --seed 25 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0375; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.987, 0.778]
object: [3.386, 3.896]
obstacles:
  - {center: [2.704, 3.143], size: [0.08, 1.856], height: 0.5, yaw_deg: -113.3}
  - {center: [3.21, 2.073], size: [1.564, 0.08], height: 0.5, yaw_deg: -113.3}
  - {center: [1.579, 2.776], size: [1.564, 0.08], height: 0.5, yaw_deg: -113.3}
  - {center: [4.438, 5.818], size: [1.03, 0.364], height: 0.72, yaw_deg: 0.0}
  - {center: [5.724, 3.922], size: [0.552, 1.046], height: 0.6, yaw_deg: 0.0}
