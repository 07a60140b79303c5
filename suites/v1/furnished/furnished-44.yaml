# aif scene random --seed 44 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1166; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.51, 2.544]
object: [5.374, 2.239]
obstacles:
  - {center: [3.936, 2.293], size: [0.716, 1.19], height: 0.79, yaw_deg: 133.3}
  - {center: [2.568, 3.993], size: [1.44, 0.592], height: 0.43, yaw_deg: 47.0}
  - {center: [0.486, 1.413], size: [0.972, 0.828], height: 0.82, yaw_deg: 0.0}
  - {center: [3.811, 0.317], size: [0.976, 0.634], height: 0.56, yaw_deg: 0.0}
  - {center: [3.892, 5.742], size: [1.286, 0.516], height: 0.52, yaw_deg: 0.0}
  - {center: [0.318, 3.897], size: [0.636, 0.592], height: 0.79, yaw_deg: 0.0}
