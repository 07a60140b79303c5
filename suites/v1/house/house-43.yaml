# aif scene random --family house --seed 43 --min-gap 0.8 --min-separation 3
# floor covered 0.0689; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.34, height: 11.44, wall_thickness: 0.1, wall_height: 0.5}
home: [5.724, 10.785]
object: [9.252, 1.761]
obstacles:
  - {center: [3.698, 2.857], size: [0.092, 5.794], height: 0.5, yaw_deg: 0.0}
  - {center: [3.698, 7.219], size: [0.092, 1.13], height: 0.5, yaw_deg: 0.0}
  - {center: [3.698, 10.052], size: [0.092, 2.856], height: 0.5, yaw_deg: 0.0}
  - {center: [7.857, 0.257], size: [0.092, 0.594], height: 0.5, yaw_deg: 0.0}
  - {center: [7.857, 5.056], size: [0.092, 7.012], height: 0.5, yaw_deg: 0.0}
  - {center: [7.857, 10.443], size: [0.092, 2.074], height: 0.5, yaw_deg: 0.0}
  - {center: [0.471, 3.68], size: [1.022, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.482, 3.68], size: [3.42, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [7.636, 3.68], size: [3.304, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [10.728, 3.68], size: [1.304, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.191, 7.392], size: [0.462, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.097, 7.392], size: [3.814, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [8.016, 7.392], size: [4.06, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [11.121, 7.392], size: [0.518, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [1.483, 1.956], size: [0.918, 0.654], height: 0.44, yaw_deg: 47.6}
  - {center: [4.952, 0.356], size: [0.588, 0.712], height: 0.84, yaw_deg: 0.0}
  - {center: [11.048, 2.024], size: [0.584, 1.378], height: 0.58, yaw_deg: 0.0}
  - {center: [0.624, 6.057], size: [1.248, 0.492], height: 0.8, yaw_deg: 0.0}
  - {center: [5.322, 5.578], size: [1.136, 0.614], height: 0.89, yaw_deg: 114.0}
  - {center: [9.458, 5.924], size: [0.714, 0.504], height: 0.74, yaw_deg: 154.5}
  - {center: [11.056, 5.785], size: [0.568, 0.938], height: 0.66, yaw_deg: 0.0}
  - {center: [6.622, 10.974], size: [0.606, 0.932], height: 0.52, yaw_deg: 0.0}
  - {center: [4.962, 9.097], size: [1.322, 0.52], height: 0.52, yaw_deg: 77.7}
  - {center: [9.35, 10.153], size: [0.83, 0.694], height: 0.7, yaw_deg: 164.6}
