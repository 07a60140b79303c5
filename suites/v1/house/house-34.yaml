# aif scene random --family house --seed 34 --min-gap 0.8 --min-separation 3
# floor covered 0.0631; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.04, height: 11.4, wall_thickness: 0.1, wall_height: 0.5}
home: [6.059, 6.231]
object: [8.741, 2.583]
obstacles:
  - {center: [3.285, 0.884], size: [0.088, 1.848], height: 0.5, yaw_deg: 0.0}
  - {center: [3.285, 3.717], size: [0.088, 1.846], height: 0.5, yaw_deg: 0.0}
  - {center: [3.285, 7.187], size: [0.088, 3.334], height: 0.5, yaw_deg: 0.0}
  - {center: [3.285, 10.598], size: [0.088, 1.684], height: 0.5, yaw_deg: 0.0}
  - {center: [6.93, 1.096], size: [0.088, 2.272], height: 0.5, yaw_deg: 0.0}
  - {center: [6.93, 3.977], size: [0.088, 1.846], height: 0.5, yaw_deg: 0.0}
  - {center: [6.93, 6.916], size: [0.088, 2.076], height: 0.5, yaw_deg: 0.0}
  - {center: [6.93, 10.18], size: [0.088, 2.52], height: 0.5, yaw_deg: 0.0}
  - {center: [2.521, 3.548], size: [5.122, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [7.359, 3.548], size: [2.598, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [9.781, 3.548], size: [0.598, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [1.875, 7.461], size: [3.83, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [6.098, 7.461], size: [2.772, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [9.249, 7.461], size: [1.662, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [5.25, 1.895], size: [1.126, 0.502], height: 0.83, yaw_deg: 170.0}
  - {center: [8.513, 0.717], size: [0.516, 1.434], height: 0.75, yaw_deg: 0.0}
  - {center: [1.772, 5.315], size: [1.25, 0.702], height: 0.47, yaw_deg: 126.8}
  - {center: [4.866, 4.975], size: [0.366, 1.098], height: 0.4, yaw_deg: 136.8}
  - {center: [9.557, 4.717], size: [0.966, 0.492], height: 0.75, yaw_deg: 0.0}
  - {center: [8.682, 6.145], size: [0.512, 0.812], height: 0.41, yaw_deg: 117.5}
  - {center: [1.449, 10.967], size: [0.472, 0.866], height: 0.68, yaw_deg: 0.0}
  - {center: [0.433, 9.177], size: [0.866, 0.424], height: 0.76, yaw_deg: 0.0}
