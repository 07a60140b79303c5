# aif scene random --family corridor --seed 43 --min-gap 0.8 --min-separation 3
# floor covered 0.0463; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.944, height: 9.56, wall_thickness: 0.1, wall_height: 0.5}
home: [1.993, 0.664]
object: [2.067, 8.967]
obstacles:
  - {center: [1.324, 0.342], size: [0.092, 0.764], height: 0.5, yaw_deg: 0.0}
  - {center: [1.324, 2.263], size: [0.092, 1.454], height: 0.5, yaw_deg: 0.0}
  - {center: [1.324, 4.26], size: [0.092, 0.68], height: 0.5, yaw_deg: 0.0}
  - {center: [1.324, 6.728], size: [0.092, 2.28], height: 0.5, yaw_deg: 0.0}
  - {center: [1.324, 9.183], size: [0.092, 0.834], height: 0.5, yaw_deg: 0.0}
  - {center: [2.742, 0.159], size: [0.092, 0.398], height: 0.5, yaw_deg: 0.0}
  - {center: [2.742, 1.874], size: [0.092, 1.424], height: 0.5, yaw_deg: 0.0}
  - {center: [2.742, 3.921], size: [0.092, 0.954], height: 0.5, yaw_deg: 0.0}
  - {center: [2.742, 5.612], size: [0.092, 0.672], height: 0.5, yaw_deg: 0.0}
  - {center: [2.742, 7.456], size: [0.092, 1.376], height: 0.5, yaw_deg: 0.0}
  - {center: [2.742, 9.315], size: [0.092, 0.57], height: 0.5, yaw_deg: 0.0}
  - {center: [0.665, 2.314], size: [1.41, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.665, 4.174], size: [1.41, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.665, 5.928000000000001], size: [1.41, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.34, 2.01], size: [1.288, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.34, 3.7159999999999997], size: [1.288, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.34, 5.529999999999999], size: [1.288, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [3.34, 7.8759999999999994], size: [1.288, 0.092], height: 0.5, yaw_deg: 0.0}
