# aif scene random --seed 37 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1203; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.487, 3.584]
object: [2.758, 0.581]
obstacles:
  - {center: [2.895, 2.574], size: [1.248, 0.84], height: 0.51, yaw_deg: 138.6}
  - {center: [0.711, 4.291], size: [1.422, 0.618], height: 0.89, yaw_deg: 0.0}
  - {center: [4.455, 5.342], size: [0.56, 1.316], height: 0.83, yaw_deg: 0.0}
  - {center: [0.32, 2.044], size: [0.64, 0.988], height: 0.77, yaw_deg: 0.0}
  - {center: [2.827, 5.698], size: [0.914, 0.604], height: 0.52, yaw_deg: 0.0}
  - {center: [5.791, 1.441], size: [0.418, 1.126], height: 0.52, yaw_deg: 0.0}
