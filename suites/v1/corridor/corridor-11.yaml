# aif scene random --family corridor --seed 11 --min-gap 0.8 --min-separation 3
# floor covered 0.0576; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.262, height: 9.6, wall_thickness: 0.1, wall_height: 0.5}
home: [1.64, 0.729]
object: [1.589, 8.706]
obstacles:
  - {center: [0.993, 0.176], size: [0.106, 0.432], height: 0.5, yaw_deg: 0.0}
  - {center: [0.993, 1.73], size: [0.106, 0.7], height: 0.5, yaw_deg: 0.0}
  - {center: [0.993, 3.674], size: [0.106, 1.232], height: 0.5, yaw_deg: 0.0}
  - {center: [0.993, 5.892], size: [0.106, 1.428], height: 0.5, yaw_deg: 0.0}
  - {center: [0.993, 7.897], size: [0.106, 0.862], height: 0.5, yaw_deg: 0.0}
  - {center: [0.993, 9.466], size: [0.106, 0.348], height: 0.5, yaw_deg: 0.0}
  - {center: [2.271, 0.146], size: [0.106, 0.372], height: 0.5, yaw_deg: 0.0}
  - {center: [2.271, 1.76], size: [0.106, 1.044], height: 0.5, yaw_deg: 0.0}
  - {center: [2.271, 3.782], size: [0.106, 1.308], height: 0.5, yaw_deg: 0.0}
  - {center: [2.271, 6.635], size: [0.106, 2.462], height: 0.5, yaw_deg: 0.0}
  - {center: [2.271, 9.206], size: [0.106, 0.868], height: 0.5, yaw_deg: 0.0}
  - {center: [0.503, 1.642], size: [1.086, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [0.503, 3.6559999999999997], size: [1.086, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [0.503, 5.6499999999999995], size: [1.086, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [0.503, 7.755999999999999], size: [1.086, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.76, 1.82], size: [1.084, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.76, 3.782], size: [1.084, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.76, 6.152], size: [1.084, 0.106], height: 0.5, yaw_deg: 0.0}
