# aif scene random --seed 31 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1198; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.692, 3.61]
object: [5.234, 0.572]
obstacles:
  - {center: [4.294, 5.622], size: [1.308, 0.756], height: 0.63, yaw_deg: 0.0}
  - {center: [1.494, 3.049], size: [1.432, 0.618], height: 0.48, yaw_deg: 122.3}
  - {center: [1.606, 5.538], size: [0.806, 0.924], height: 0.72, yaw_deg: 0.0}
  - {center: [4.401, 2.196], size: [0.872, 0.796], height: 0.68, yaw_deg: 22.6}
  - {center: [2.696, 0.315], size: [0.856, 0.63], height: 0.48, yaw_deg: 0.0}
  - {center: [0.457, 1.531], size: [0.914, 0.512], height: 0.78, yaw_deg: 0.0}
