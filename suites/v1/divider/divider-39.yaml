# aif scene random --family divider --seed 39 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0602; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.376, 4.545]
object: [0.511, 3.658]
obstacles:
  - {center: [3.434, 0.58], size: [0.084, 1.24], height: 0.5, yaw_deg: 0.0}
  - {center: [3.434, 4.055], size: [0.084, 3.97], height: 0.5, yaw_deg: 0.0}
  - {center: [1.468, 5.769], size: [1.214, 0.462], height: 0.71, yaw_deg: 0.0}
  - {center: [1.487, 0.209], size: [1.098, 0.418], height: 0.65, yaw_deg: 0.0}
  - {center: [4.61, 5.581], size: [0.468, 0.838], height: 0.68, yaw_deg: 0.0}
  - {center: [5.716, 3.084], size: [0.568, 0.618], height: 0.59, yaw_deg: 0.0}
