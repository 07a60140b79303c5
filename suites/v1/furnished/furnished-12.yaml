# aif scene random --seed 12 --obstacles 6 --clutter 0.12 --min-gap 0.8 --narrow-gaps 0 --narrow-gap 0.55 --dead-ends 0 --room-width 6 --room-height 6 --min-separation 3 --flush 0.35
# clutter drawn 0.1200, floor covered 0.1184; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.537, 4.12]
object: [5.295, 2.256]
obstacles:
  - {center: [4.155, 0.498], size: [0.844, 0.996], height: 0.84, yaw_deg: 0.0}
  - {center: [0.759, 2.117], size: [1.518, 0.55], height: 0.89, yaw_deg: 0.0}
  - {center: [1.776, 5.667], size: [1.24, 0.666], height: 0.9, yaw_deg: 0.0}
  - {center: [4.587, 5.499], size: [0.814, 1.002], height: 0.57, yaw_deg: 0.0}
  - {center: [4.128, 3.27], size: [1.344, 0.452], height: 0.46, yaw_deg: 52.4}
  - {center: [1.616, 0.178], size: [0.894, 0.356], height: 0.78, yaw_deg: 0.0}
