# aif scene random --seed 2 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1207; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.513, 2.549]
object: [0.649, 3.684]
obstacles:
  - {center: [4.406, 3.718], size: [1.534, 0.676], height: 0.77, yaw_deg: 49.1}
  - {center: [5.535, 1.97], size: [0.93, 0.804], height: 0.82, yaw_deg: 0.0}
  - {center: [2.019, 3.71], size: [1.086, 0.652], height: 0.87, yaw_deg: 164.7}
  - {center: [4.234, 5.749], size: [1.356, 0.502], height: 0.63, yaw_deg: 0.0}
  - {center: [3.179, 0.658], size: [0.5, 1.316], height: 0.56, yaw_deg: 0.0}
  - {center: [1.714, 1.962], size: [0.998, 0.492], height: 0.45, yaw_deg: 132.9}
