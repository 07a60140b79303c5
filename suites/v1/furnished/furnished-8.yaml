# aif scene random --seed 8 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1202; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.971, 3.225]
object: [5.347, 3.92]
obstacles:
  - {center: [0.474, 1.332], size: [0.948, 1.036], height: 0.57, yaw_deg: 0.0}
  - {center: [2.905, 5.644], size: [1.298, 0.712], height: 0.47, yaw_deg: 0.0}
  - {center: [5.519, 2.844], size: [0.962, 0.848], height: 0.56, yaw_deg: 0.0}
  - {center: [3.462, 0.528], size: [0.658, 1.056], height: 0.59, yaw_deg: 0.0}
  - {center: [2.978, 2.872], size: [0.424, 1.086], height: 0.68, yaw_deg: 102.0}
  - {center: [0.555, 4.774], size: [1.11, 0.398], height: 0.8, yaw_deg: 0.0}
