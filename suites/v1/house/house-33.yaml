# aif scene random --family house --seed 33 --min-gap 0.8 --min-separation 3
# floor covered 0.0474; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.94, height: 10.7, wall_thickness: 0.1, wall_height: 0.5}
home: [6.869, 9.94]
object: [1.946, 1.318]
obstacles:
  - {center: [4.347, 2.193], size: [0.086, 4.466], height: 0.5, yaw_deg: 0.0}
  - {center: [4.347, 7.332], size: [0.086, 3.9], height: 0.5, yaw_deg: 0.0}
  - {center: [4.347, 10.492], size: [0.086, 0.496], height: 0.5, yaw_deg: 0.0}
  - {center: [7.847, 0.271], size: [0.086, 0.622], height: 0.5, yaw_deg: 0.0}
  - {center: [7.847, 3.427], size: [0.086, 3.854], height: 0.5, yaw_deg: 0.0}
  - {center: [7.847, 6.795], size: [0.086, 1.302], height: 0.5, yaw_deg: 0.0}
  - {center: [7.847, 9.537], size: [0.086, 2.406], height: 0.5, yaw_deg: 0.0}
  - {center: [0.774, 3.384], size: [1.628, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [3.757, 3.384], size: [2.35, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [8.889, 3.384], size: [6.182, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [0.683, 6.783], size: [1.446, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [3.697, 6.783], size: [2.754, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [7.783, 6.783], size: [3.63, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [11.265, 6.783], size: [1.43, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [2.918, 0.35], size: [0.522, 0.7], height: 0.56, yaw_deg: 0.0}
  - {center: [2.528, 5.136], size: [0.634, 0.976], height: 0.64, yaw_deg: 15.1}
  - {center: [6.081, 5.131], size: [0.736, 0.552], height: 0.78, yaw_deg: 117.4}
  - {center: [11.73, 5.187], size: [0.42, 1.256], height: 0.89, yaw_deg: 0.0}
  - {center: [2.433, 8.438], size: [0.658, 1.032], height: 0.75, yaw_deg: 48.9}
  - {center: [5.757, 10.387], size: [0.67, 0.626], height: 0.66, yaw_deg: 0.0}
