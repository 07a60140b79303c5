# aif scene random --seed 19 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1194; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.308, 1.391]
object: [5.033, 5.378]
obstacles:
  - {center: [1.372, 0.68], size: [0.736, 1.36], height: 0.54, yaw_deg: 0.0}
  - {center: [0.649, 2.799], size: [1.298, 0.732], height: 0.52, yaw_deg: 0.0}
  - {center: [3.92, 5.458], size: [0.764, 1.084], height: 0.55, yaw_deg: 0.0}
  - {center: [5.726, 3.805], size: [0.548, 1.452], height: 0.4, yaw_deg: 0.0}
  - {center: [4.63, 0.187], size: [0.996, 0.374], height: 0.47, yaw_deg: 0.0}
  - {center: [2.908, 0.356], size: [0.522, 0.712], height: 0.51, yaw_deg: 0.0}
