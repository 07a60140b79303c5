# aif scene random --family house --seed 45 --min-gap 0.8 --min-separation 3
# floor covered 0.0741; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.7, height: 10.32, wall_thickness: 0.1, wall_height: 0.5}
home: [10.957, 1.361]
object: [1.882, 7.446]
obstacles:
  - {center: [2.889, 0.292], size: [0.086, 0.664], height: 0.5, yaw_deg: 0.0}
  - {center: [2.889, 3.32], size: [0.086, 3.736], height: 0.5, yaw_deg: 0.0}
  - {center: [2.889, 6.685], size: [0.086, 1.094], height: 0.5, yaw_deg: 0.0}
  - {center: [2.889, 9.21], size: [0.086, 2.3], height: 0.5, yaw_deg: 0.0}
  - {center: [5.893, 0.296], size: [0.086, 0.672], height: 0.5, yaw_deg: 0.0}
  - {center: [5.893, 3.249], size: [0.086, 3.302], height: 0.5, yaw_deg: 0.0}
  - {center: [5.893, 6.802], size: [0.086, 1.84], height: 0.5, yaw_deg: 0.0}
  - {center: [5.893, 9.538], size: [0.086, 1.644], height: 0.5, yaw_deg: 0.0}
  - {center: [8.518, 0.91], size: [0.086, 1.9], height: 0.5, yaw_deg: 0.0}
  - {center: [8.518, 3.92], size: [0.086, 2.56], height: 0.5, yaw_deg: 0.0}
  - {center: [8.518, 7.352], size: [0.086, 2.688], height: 0.5, yaw_deg: 0.0}
  - {center: [8.518, 9.995], size: [0.086, 0.73], height: 0.5, yaw_deg: 0.0}
  - {center: [2.052, 3.443], size: [4.184, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [5.724, 3.443], size: [1.44, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [8.879, 3.443], size: [3.182, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [11.513, 3.443], size: [0.454, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [4.428, 6.785], size: [8.936, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [10.789, 6.785], size: [1.902, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [0.687, 2.177], size: [1.374, 0.502], height: 0.68, yaw_deg: 0.0}
  - {center: [10.01, 0.641], size: [0.624, 1.282], height: 0.56, yaw_deg: 0.0}
  - {center: [7.122, 5.156], size: [1.188, 0.47], height: 0.6, yaw_deg: 91.8}
  - {center: [11.337, 4.997], size: [0.726, 0.914], height: 0.48, yaw_deg: 0.0}
  - {center: [0.297, 8.886], size: [0.594, 0.572], height: 0.66, yaw_deg: 0.0}
  - {center: [1.644, 9.894], size: [0.396, 0.852], height: 0.86, yaw_deg: 0.0}
  - {center: [4.47, 8.941], size: [0.928, 0.754], height: 0.89, yaw_deg: 176.1}
  - {center: [7.075, 9.865], size: [0.486, 0.91], height: 0.63, yaw_deg: 0.0}
  - {center: [9.996, 9.899], size: [0.872, 0.842], height: 0.53, yaw_deg: 0.0}
