# aif scene random --family house --seed 10 --min-gap 0.8 --min-separation 3
# floor covered 0.0748; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.66, height: 10.28, wall_thickness: 0.1, wall_height: 0.5}
home: [8.117, 0.627]
object: [1.294, 5.974]
obstacles:
  - {center: [3.214, 0.509], size: [0.09, 1.098], height: 0.5, yaw_deg: 0.0}
  - {center: [3.214, 4.636], size: [0.09, 5.372], height: 0.5, yaw_deg: 0.0}
  - {center: [3.214, 9.245], size: [0.09, 2.15], height: 0.5, yaw_deg: 0.0}
  - {center: [6.511, 0.662], size: [0.09, 1.404], height: 0.5, yaw_deg: 0.0}
  - {center: [6.511, 3.627], size: [0.09, 2.978], height: 0.5, yaw_deg: 0.0}
  - {center: [6.511, 7.499], size: [0.09, 3.206], height: 0.5, yaw_deg: 0.0}
  - {center: [6.511, 10.118], size: [0.09, 0.404], height: 0.5, yaw_deg: 0.0}
  - {center: [2.27, 3.169], size: [4.62, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [6.25, 3.169], size: [1.736, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [8.842, 3.169], size: [1.716, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [0.39, 6.644], size: [0.86, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [3.454, 6.644], size: [3.388, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [6.524, 6.644], size: [1.112, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [8.847, 6.644], size: [1.706, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [1.546, 0.308], size: [1.268, 0.616], height: 0.45, yaw_deg: 0.0}
  - {center: [9.295, 1.397], size: [0.73, 1.086], height: 0.47, yaw_deg: 0.0}
  - {center: [5.065, 5.078], size: [1.168, 0.59], height: 0.72, yaw_deg: 99.3}
  - {center: [8.055, 4.863], size: [0.644, 1.184], height: 0.49, yaw_deg: 176.9}
  - {center: [5.202, 9.891], size: [0.754, 0.778], height: 0.51, yaw_deg: 0.0}
  - {center: [9.326, 8.71], size: [0.668, 1.286], height: 0.63, yaw_deg: 0.0}
