# aif scene random --family house --seed 49 --min-gap 0.8 --min-separation 3
# floor covered 0.0988; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.28, height: 9.08, wall_thickness: 0.1, wall_height: 0.5}
home: [3.917, 4.804]
object: [1.514, 7.815]
obstacles:
  - {center: [3.224, 2.226], size: [0.086, 4.532], height: 0.5, yaw_deg: 0.0}
  - {center: [3.224, 7.19], size: [0.086, 3.86], height: 0.5, yaw_deg: 0.0}
  - {center: [6.378, 0.468], size: [0.086, 1.016], height: 0.5, yaw_deg: 0.0}
  - {center: [6.378, 2.748], size: [0.086, 1.804], height: 0.5, yaw_deg: 0.0}
  - {center: [6.378, 5.567], size: [0.086, 2.226], height: 0.5, yaw_deg: 0.0}
  - {center: [6.378, 8.341], size: [0.086, 1.558], height: 0.5, yaw_deg: 0.0}
  - {center: [0.613, 3.091], size: [1.306, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [3.196, 3.091], size: [2.188, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [6.449, 3.091], size: [2.566, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [8.981, 3.091], size: [0.678, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [0.523, 5.891], size: [1.126, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [2.8, 5.891], size: [1.844, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [5.866, 5.891], size: [2.3, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [8.565, 5.891], size: [1.51, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [1.57, 0.51], size: [0.558, 1.02], height: 0.62, yaw_deg: 0.0}
  - {center: [0.337, 1.909], size: [0.674, 0.48], height: 0.62, yaw_deg: 0.0}
  - {center: [4.492, 0.81], size: [0.544, 1.62], height: 0.4, yaw_deg: 0.0}
  - {center: [7.763, 0.541], size: [0.558, 1.082], height: 0.81, yaw_deg: 0.0}
  - {center: [0.672, 4.638], size: [1.344, 0.656], height: 0.59, yaw_deg: 0.0}
  - {center: [8.506, 4.73], size: [1.548, 0.542], height: 0.73, yaw_deg: 0.0}
  - {center: [0.442, 7.489], size: [0.884, 0.35], height: 0.9, yaw_deg: 0.0}
  - {center: [4.671, 7.51], size: [0.61, 1.002], height: 0.46, yaw_deg: 149.0}
  - {center: [8.617, 7.551], size: [1.326, 0.468], height: 0.56, yaw_deg: 0.0}
  - {center: [7.712, 8.927], size: [0.796, 0.306], height: 0.51, yaw_deg: 0.0}
