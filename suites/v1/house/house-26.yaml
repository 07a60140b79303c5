# aif scene random --family house --seed 26 --min-gap 0.8 --min-separation 3
# floor covered 0.0788; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.82, height: 11.24, wall_thickness: 0.1, wall_height: 0.5}
home: [3.001, 9.197]
object: [4.636, 0.644]
obstacles:
  - {center: [3.698, 0.288], size: [0.114, 0.656], height: 0.5, yaw_deg: 0.0}
  - {center: [3.698, 2.517], size: [0.114, 1.99], height: 0.5, yaw_deg: 0.0}
  - {center: [3.698, 5.175], size: [0.114, 1.678], height: 0.5, yaw_deg: 0.0}
  - {center: [3.698, 7.97], size: [0.114, 2.104], height: 0.5, yaw_deg: 0.0}
  - {center: [3.698, 10.533], size: [0.114, 1.494], height: 0.5, yaw_deg: 0.0}
  - {center: [7.829, 0.904], size: [0.114, 1.888], height: 0.5, yaw_deg: 0.0}
  - {center: [7.829, 3.416], size: [0.114, 1.496], height: 0.5, yaw_deg: 0.0}
  - {center: [7.829, 7.303], size: [0.114, 4.37], height: 0.5, yaw_deg: 0.0}
  - {center: [7.829, 10.825], size: [0.114, 0.91], height: 0.5, yaw_deg: 0.0}
  - {center: [4.641, 3.059], size: [9.362, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [11.069, 3.059], size: [1.582, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [0.769, 5.555], size: [1.618, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [5.674, 5.555], size: [6.54, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [10.887, 5.555], size: [1.946, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [1.124, 8.623], size: [2.328, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [3.917, 8.623], size: [1.526, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [7.634, 8.623], size: [4.112, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [11.194, 8.623], size: [1.332, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [11.609, 1.4], size: [0.422, 1.008], height: 0.63, yaw_deg: 0.0}
  - {center: [9.835, 0.334], size: [1.132, 0.668], height: 0.71, yaw_deg: 0.0}
  - {center: [5.218, 4.376], size: [0.466, 1.086], height: 0.83, yaw_deg: 97.2}
  - {center: [11.361, 4.271], size: [0.918, 0.698], height: 0.88, yaw_deg: 0.0}
  - {center: [1.433, 7.356], size: [1.184, 0.606], height: 0.68, yaw_deg: 7.4}
  - {center: [5.992, 7.145], size: [0.956, 0.44], height: 0.76, yaw_deg: 9.0}
  - {center: [10.094, 7.05], size: [1.01, 0.404], height: 0.89, yaw_deg: 156.7}
  - {center: [0.568, 10.189], size: [1.136, 0.442], height: 0.84, yaw_deg: 0.0}
  - {center: [6.66, 10.836], size: [0.524, 0.808], height: 0.65, yaw_deg: 0.0}
  - {center: [11.594, 9.914], size: [0.452, 0.758], height: 0.64, yaw_deg: 0.0}
