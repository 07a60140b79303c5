# aif scene random --seed 9 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1196; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.162, 0.683]
object: [1.549, 5.009]
obstacles:
  - {center: [5.688, 3.405], size: [0.624, 1.414], height: 0.81, yaw_deg: 0.0}
  - {center: [0.332, 2.686], size: [0.664, 1.318], height: 0.52, yaw_deg: 0.0}
  - {center: [3.744, 4.203], size: [1.3, 0.574], height: 0.52, yaw_deg: 68.8}
  - {center: [2.704, 0.584], size: [0.546, 1.168], height: 0.42, yaw_deg: 0.0}
  - {center: [2.147, 3.02], size: [0.522, 1.136], height: 0.48, yaw_deg: 26.5}
  - {center: [4.775, 0.638], size: [0.458, 1.276], height: 0.73, yaw_deg: 0.0}
