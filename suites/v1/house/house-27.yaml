# aif scene random --family house --seed 27 --min-gap 0.8 --min-separation 3
# floor covered 0.0809; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.06, height: 9.26, wall_thickness: 0.1, wall_height: 0.5}
home: [8.449, 5.099]
object: [2.521, 8.187]
obstacles:
  - {center: [3.448, 1.804], size: [0.082, 3.688], height: 0.5, yaw_deg: 0.0}
  - {center: [3.448, 5.82], size: [0.082, 2.84], height: 0.5, yaw_deg: 0.0}
  - {center: [3.448, 8.645], size: [0.082, 1.31], height: 0.5, yaw_deg: 0.0}
  - {center: [6.547, 0.88], size: [0.082, 1.84], height: 0.5, yaw_deg: 0.0}
  - {center: [6.547, 3.508], size: [0.082, 1.784], height: 0.5, yaw_deg: 0.0}
  - {center: [6.547, 6.286], size: [0.082, 1.816], height: 0.5, yaw_deg: 0.0}
  - {center: [6.547, 8.688], size: [0.082, 1.224], height: 0.5, yaw_deg: 0.0}
  - {center: [0.242, 3.113], size: [0.564, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [3.015, 3.113], size: [3.082, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [6.458, 3.113], size: [2.268, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [9.27, 3.113], size: [1.66, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [0.831, 6.316], size: [1.742, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [5.02, 6.316], size: [5.056, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [9.283, 6.316], size: [1.634, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [2.182, 0.69], size: [0.592, 1.38], height: 0.82, yaw_deg: 0.0}
  - {center: [5.036, 0.646], size: [0.668, 1.292], height: 0.55, yaw_deg: 0.0}
  - {center: [8.534, 0.184], size: [1.048, 0.368], height: 0.54, yaw_deg: 0.0}
  - {center: [5.031, 4.528], size: [0.97, 0.708], height: 0.49, yaw_deg: 93.3}
  - {center: [9.832, 4.508], size: [0.456, 0.764], height: 0.51, yaw_deg: 0.0}
  - {center: [0.527, 7.541], size: [1.054, 0.584], height: 0.67, yaw_deg: 0.0}
  - {center: [9.395, 7.493], size: [1.33, 0.56], height: 0.61, yaw_deg: 0.0}
  - {center: [8.64, 8.929], size: [1.002, 0.662], height: 0.77, yaw_deg: 0.0}
