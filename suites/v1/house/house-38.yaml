# aif scene random --family house --seed 38 --min-gap 0.8 --min-separation 3
# floor covered 0.0747; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.98, height: 9.56, wall_thickness: 0.1, wall_height: 0.5}
home: [7.032, 1.607]
object: [7.354, 8.15]
obstacles:
  - {center: [3.13, 0.618], size: [0.084, 1.316], height: 0.5, yaw_deg: 0.0}
  - {center: [3.13, 2.955], size: [0.084, 1.666], height: 0.5, yaw_deg: 0.0}
  - {center: [3.13, 6.445], size: [0.084, 3.326], height: 0.5, yaw_deg: 0.0}
  - {center: [3.13, 9.33], size: [0.084, 0.54], height: 0.5, yaw_deg: 0.0}
  - {center: [6.107, 1.916], size: [0.084, 3.912], height: 0.5, yaw_deg: 0.0}
  - {center: [6.107, 6.016], size: [0.084, 2.756], height: 0.5, yaw_deg: 0.0}
  - {center: [6.107, 8.966], size: [0.084, 1.268], height: 0.5, yaw_deg: 0.0}
  - {center: [8.726, 0.277], size: [0.084, 0.634], height: 0.5, yaw_deg: 0.0}
  - {center: [8.726, 2.767], size: [0.084, 2.582], height: 0.5, yaw_deg: 0.0}
  - {center: [8.726, 6.268], size: [0.084, 2.544], height: 0.5, yaw_deg: 0.0}
  - {center: [8.726, 8.981], size: [0.084, 1.238], height: 0.5, yaw_deg: 0.0}
  - {center: [1.988, 3.239], size: [4.056, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [5.653, 3.239], size: [1.666, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [9.63, 3.239], size: [4.78, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [0.653, 6.51], size: [1.386, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [3.573, 6.51], size: [2.622, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [7.584, 6.51], size: [3.712, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [11.204, 6.51], size: [1.632, 0.084], height: 0.5, yaw_deg: 0.0}
  - {center: [0.665, 1.703], size: [1.33, 0.468], height: 0.78, yaw_deg: 0.0}
  - {center: [4.237, 0.478], size: [0.492, 0.956], height: 0.44, yaw_deg: 0.0}
  - {center: [11.495, 1.364], size: [0.97, 0.894], height: 0.48, yaw_deg: 0.0}
  - {center: [4.346, 4.586], size: [0.694, 0.954], height: 0.89, yaw_deg: 169.8}
  - {center: [7.319, 4.801], size: [0.366, 0.976], height: 0.47, yaw_deg: 175.2}
  - {center: [11.454, 4.987], size: [1.052, 0.756], height: 0.65, yaw_deg: 0.0}
  - {center: [0.231, 7.988], size: [0.462, 0.83], height: 0.69, yaw_deg: 0.0}
  - {center: [1.487, 9.336], size: [1.08, 0.448], height: 0.77, yaw_deg: 0.0}
  - {center: [10.339, 7.932], size: [0.412, 0.762], height: 0.83, yaw_deg: 86.1}
