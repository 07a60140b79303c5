# aif scene random --family corridor --seed 30 --min-gap 0.8 --min-separation 3
# floor covered 0.0526; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.668, height: 9.12, wall_thickness: 0.1, wall_height: 0.5}
home: [1.798, 0.779]
object: [1.789, 8.588]
obstacles:
  - {center: [1.172, 0.329], size: [0.092, 0.738], height: 0.5, yaw_deg: 0.0}
  - {center: [1.172, 2.139], size: [0.092, 0.958], height: 0.5, yaw_deg: 0.0}
  - {center: [1.172, 4.179], size: [0.092, 1.134], height: 0.5, yaw_deg: 0.0}
  - {center: [1.172, 5.932], size: [0.092, 0.744], height: 0.5, yaw_deg: 0.0}
  - {center: [1.172, 7.507], size: [0.092, 0.702], height: 0.5, yaw_deg: 0.0}
  - {center: [1.172, 8.987], size: [0.092, 0.346], height: 0.5, yaw_deg: 0.0}
  - {center: [2.38, 0.187], size: [0.092, 0.454], height: 0.5, yaw_deg: 0.0}
  - {center: [2.38, 1.769], size: [0.092, 1.074], height: 0.5, yaw_deg: 0.0}
  - {center: [2.38, 3.677], size: [0.092, 1.038], height: 0.5, yaw_deg: 0.0}
  - {center: [2.38, 5.6], size: [0.092, 0.852], height: 0.5, yaw_deg: 0.0}
  - {center: [2.38, 7.25], size: [0.092, 0.772], height: 0.5, yaw_deg: 0.0}
  - {center: [2.38, 8.813], size: [0.092, 0.694], height: 0.5, yaw_deg: 0.0}
  - {center: [0.589, 2.222], size: [1.258, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.589, 3.9859999999999998], size: [1.258, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.589, 5.814], size: [1.258, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.589, 7.502], size: [1.258, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.021, 1.604], size: [1.374, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.021, 3.498], size: [1.374, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.021, 5.722], size: [1.374, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.021, 7.362], size: [1.374, 0.092], height: 0.5, yaw_deg: 0.0}
