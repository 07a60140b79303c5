# aif scene random --family utrap --seed 23 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0255; 8 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.486, 5.106]
object: [2.317, 1.849]
obstacles:
  - {center: [2.568, 2.735], size: [0.1, 1.97], height: 0.5, yaw_deg: 46.4}
  - {center: [2.423, 3.938], size: [1.542, 0.1], height: 0.5, yaw_deg: 46.4}
  - {center: [3.777, 2.648], size: [1.542, 0.1], height: 0.5, yaw_deg: 46.4}
  - {center: [2.566, 5.772], size: [0.914, 0.456], height: 0.81, yaw_deg: 0.0}
