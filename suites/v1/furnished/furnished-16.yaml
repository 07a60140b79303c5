# aif scene random --seed 16 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1194; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.369, 0.99]
object: [1.552, 5.313]
obstacles:
  - {center: [5.309, 3.37], size: [1.382, 0.658], height: 0.46, yaw_deg: 0.0}
  - {center: [1.699, 3.071], size: [1.486, 0.528], height: 0.79, yaw_deg: 133.0}
  - {center: [0.461, 1.524], size: [0.922, 0.818], height: 0.6, yaw_deg: 0.0}
  - {center: [3.032, 4.533], size: [0.948, 0.712], height: 0.42, yaw_deg: 175.9}
  - {center: [3.234, 0.629], size: [0.526, 1.258], height: 0.84, yaw_deg: 0.0}
  - {center: [4.738, 0.587], size: [0.456, 1.174], height: 0.45, yaw_deg: 0.0}
