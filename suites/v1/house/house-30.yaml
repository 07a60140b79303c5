# aif scene random --family house --seed 30 --min-gap 0.8 --min-separation 3
# floor covered 0.0756; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.68, height: 9.86, wall_thickness: 0.1, wall_height: 0.5}
home: [10.008, 5.496]
object: [6.249, 1.856]
obstacles:
  - {center: [3.811, 0.187], size: [0.102, 0.454], height: 0.5, yaw_deg: 0.0}
  - {center: [3.811, 3.207], size: [0.102, 4.062], height: 0.5, yaw_deg: 0.0}
  - {center: [3.811, 6.583], size: [0.102, 1.062], height: 0.5, yaw_deg: 0.0}
  - {center: [3.811, 8.963], size: [0.102, 1.874], height: 0.5, yaw_deg: 0.0}
  - {center: [6.972, 2.537], size: [0.102, 5.154], height: 0.5, yaw_deg: 0.0}
  - {center: [6.972, 7.0], size: [0.102, 2.088], height: 0.5, yaw_deg: 0.0}
  - {center: [6.972, 9.358], size: [0.102, 1.084], height: 0.5, yaw_deg: 0.0}
  - {center: [0.37, 3.156], size: [0.82, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [5.061, 3.156], size: [6.966, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [10.118, 3.156], size: [1.204, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.228, 6.756], size: [0.536, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [3.322, 6.756], size: [4.076, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [7.564, 6.756], size: [2.552, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [10.185, 6.756], size: [1.07, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.417, 1.532], size: [0.874, 0.508], height: 0.63, yaw_deg: 137.0}
  - {center: [0.379, 1.861], size: [0.758, 0.766], height: 0.75, yaw_deg: 0.0}
  - {center: [0.462, 5.299], size: [0.924, 0.884], height: 0.67, yaw_deg: 0.0}
  - {center: [2.31, 4.763], size: [0.596, 0.87], height: 0.74, yaw_deg: 51.2}
  - {center: [8.685, 4.536], size: [0.946, 0.486], height: 0.72, yaw_deg: 66.5}
  - {center: [1.633, 9.162], size: [0.544, 1.396], height: 0.75, yaw_deg: 0.0}
  - {center: [5.642, 9.162], size: [0.566, 1.396], height: 0.64, yaw_deg: 0.0}
  - {center: [8.687, 8.389], size: [0.99, 0.388], height: 0.75, yaw_deg: 4.5}
