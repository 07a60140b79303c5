# aif scene random --seed 33 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1193; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.013, 1.124]
object: [2.949, 5.078]
obstacles:
  - {center: [5.334, 2.141], size: [1.332, 0.684], height: 0.63, yaw_deg: 0.0}
  - {center: [0.293, 2.872], size: [0.586, 1.346], height: 0.58, yaw_deg: 0.0}
  - {center: [3.897, 5.318], size: [0.522, 1.364], height: 0.86, yaw_deg: 0.0}
  - {center: [1.841, 5.639], size: [0.976, 0.722], height: 0.87, yaw_deg: 0.0}
  - {center: [3.224, 2.33], size: [0.58, 1.134], height: 0.79, yaw_deg: 126.8}
  - {center: [5.681, 3.963], size: [0.638, 0.854], height: 0.8, yaw_deg: 0.0}
