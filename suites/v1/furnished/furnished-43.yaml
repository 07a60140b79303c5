# aif scene random --seed 43 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1204; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.406, 4.577]
object: [1.951, 2.459]
obstacles:
  - {center: [2.489, 0.787], size: [0.686, 1.574], height: 0.89, yaw_deg: 0.0}
  - {center: [5.344, 3.005], size: [1.312, 0.668], height: 0.87, yaw_deg: 0.0}
  - {center: [0.367, 4.576], size: [0.734, 1.028], height: 0.44, yaw_deg: 0.0}
  - {center: [2.261, 3.706], size: [0.948, 0.674], height: 0.86, yaw_deg: 20.7}
  - {center: [2.986, 5.741], size: [1.036, 0.518], height: 0.85, yaw_deg: 0.0}
  - {center: [0.527, 1.878], size: [1.054, 0.412], height: 0.82, yaw_deg: 0.0}
