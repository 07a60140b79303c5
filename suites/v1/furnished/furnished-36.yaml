# aif scene random --seed 36 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1205; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.274, 3.02]
object: [5.421, 2.575]
obstacles:
  - {center: [4.289, 5.571], size: [1.158, 0.858], height: 0.54, yaw_deg: 0.0}
  - {center: [2.266, 1.62], size: [1.262, 0.626], height: 0.66, yaw_deg: 25.2}
  - {center: [2.362, 4.421], size: [1.11, 0.666], height: 0.51, yaw_deg: 155.1}
  - {center: [3.956, 0.319], size: [1.122, 0.638], height: 0.82, yaw_deg: 0.0}
  - {center: [0.268, 1.76], size: [0.536, 1.27], height: 0.66, yaw_deg: 0.0}
  - {center: [4.121, 2.797], size: [0.828, 0.486], height: 0.89, yaw_deg: 34.4}
