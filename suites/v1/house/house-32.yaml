# aif scene random --family house --seed 32 --min-gap 0.8 --min-separation 3
# floor covered 0.0671; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.7, height: 10.38, wall_thickness: 0.1, wall_height: 0.5}
home: [9.679, 4.945]
object: [2.543, 8.017]
obstacles:
  - {center: [3.693, 0.308], size: [0.106, 0.696], height: 0.5, yaw_deg: 0.0}
  - {center: [3.693, 3.094], size: [0.106, 2.888], height: 0.5, yaw_deg: 0.0}
  - {center: [3.693, 7.94], size: [0.106, 4.96], height: 0.5, yaw_deg: 0.0}
  - {center: [7.89, 0.626], size: [0.106, 1.332], height: 0.5, yaw_deg: 0.0}
  - {center: [7.89, 3.419], size: [0.106, 2.49], height: 0.5, yaw_deg: 0.0}
  - {center: [7.89, 7.963], size: [0.106, 4.914], height: 0.5, yaw_deg: 0.0}
  - {center: [0.383, 3.289], size: [0.846, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [3.362, 3.289], size: [3.148, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [7.238, 3.289], size: [2.988, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [10.697, 3.289], size: [2.086, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [0.393, 7.124], size: [0.866, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [4.005, 7.124], size: [4.622, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [8.74, 7.124], size: [3.22, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [11.455, 7.124], size: [0.57, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [1.233, 0.425], size: [0.68, 0.85], height: 0.79, yaw_deg: 0.0}
  - {center: [5.671, 0.532], size: [0.412, 1.064], height: 0.64, yaw_deg: 0.0}
  - {center: [1.927, 5.792], size: [0.932, 0.51], height: 0.83, yaw_deg: 173.8}
  - {center: [5.551, 5.318], size: [0.604, 1.35], height: 0.87, yaw_deg: 28.2}
  - {center: [10.628, 5.567], size: [1.204, 0.406], height: 0.79, yaw_deg: 93.9}
  - {center: [1.432, 9.892], size: [0.466, 0.976], height: 0.62, yaw_deg: 0.0}
  - {center: [5.585, 8.836], size: [1.262, 0.506], height: 0.84, yaw_deg: 72.4}
  - {center: [9.427, 8.869], size: [1.204, 0.626], height: 0.46, yaw_deg: 128.3}
