# aif scene random --family corridor --seed 32 --min-gap 0.8 --min-separation 3
# floor covered 0.0480; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.8, height: 3.792, wall_thickness: 0.1, wall_height: 0.5}
home: [0.924, 1.984]
object: [8.912, 2.038]
obstacles:
  - {center: [0.344, 1.313], size: [0.768, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [1.814, 1.313], size: [0.54, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [3.859, 1.313], size: [1.746, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [6.992, 1.313], size: [2.68, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [9.533, 1.313], size: [0.614, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [0.157, 2.587], size: [0.394, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [1.618, 2.587], size: [0.78, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [3.646, 2.587], size: [1.304, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [5.674, 2.587], size: [0.94, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [7.814, 2.587], size: [1.648, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [9.667, 2.587], size: [0.346, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [1.802, 0.659], size: [0.09, 1.398], height: 0.5, yaw_deg: 0.0}
  - {center: [4.038, 0.659], size: [0.09, 1.398], height: 0.5, yaw_deg: 0.0}
  - {center: [6.3740000000000006, 0.659], size: [0.09, 1.398], height: 0.5, yaw_deg: 0.0}
  - {center: [1.61, 3.187], size: [0.09, 1.29], height: 0.5, yaw_deg: 0.0}
  - {center: [3.7620000000000005, 3.187], size: [0.09, 1.29], height: 0.5, yaw_deg: 0.0}
  - {center: [5.686, 3.187], size: [0.09, 1.29], height: 0.5, yaw_deg: 0.0}
  - {center: [7.664, 3.187], size: [0.09, 1.29], height: 0.5, yaw_deg: 0.0}
