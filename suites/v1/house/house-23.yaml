# aif scene random --family house --seed 23 --min-gap 0.8 --min-separation 3
# floor covered 0.0648; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.58, height: 9.82, wall_thickness: 0.1, wall_height: 0.5}
home: [4.993, 5.208]
object: [9.495, 7.627]
obstacles:
  - {center: [2.733, 0.997], size: [0.118, 2.074], height: 0.5, yaw_deg: 0.0}
  - {center: [2.733, 6.431], size: [0.118, 6.858], height: 0.5, yaw_deg: 0.0}
  - {center: [5.931, 0.751], size: [0.118, 1.582], height: 0.5, yaw_deg: 0.0}
  - {center: [5.931, 3.577], size: [0.118, 2.186], height: 0.5, yaw_deg: 0.0}
  - {center: [5.931, 6.298], size: [0.118, 1.644], height: 0.5, yaw_deg: 0.0}
  - {center: [5.931, 8.95], size: [0.118, 1.82], height: 0.5, yaw_deg: 0.0}
  - {center: [8.425, 0.579], size: [0.118, 1.238], height: 0.5, yaw_deg: 0.0}
  - {center: [8.425, 5.095], size: [0.118, 5.938], height: 0.5, yaw_deg: 0.0}
  - {center: [8.425, 9.423], size: [0.118, 0.874], height: 0.5, yaw_deg: 0.0}
  - {center: [0.73, 3.365], size: [1.54, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.483, 3.365], size: [2.362, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [6.011, 3.365], size: [0.99, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [8.203, 3.365], size: [1.618, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [10.813, 3.365], size: [1.614, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [0.761, 6.732], size: [1.602, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [4.444, 6.732], size: [4.18, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [8.168, 6.732], size: [1.652, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [10.748, 6.732], size: [1.744, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [4.077, 0.284], size: [0.964, 0.568], height: 0.74, yaw_deg: 0.0}
  - {center: [7.244, 1.782], size: [0.452, 0.698], height: 0.68, yaw_deg: 25.6}
  - {center: [10.961, 5.389], size: [1.238, 0.534], height: 0.61, yaw_deg: 0.0}
  - {center: [0.501, 8.7], size: [1.002, 0.408], height: 0.8, yaw_deg: 0.0}
  - {center: [4.127, 8.196], size: [0.932, 0.47], height: 0.77, yaw_deg: 98.8}
  - {center: [11.212, 8.025], size: [0.736, 0.408], height: 0.51, yaw_deg: 0.0}
