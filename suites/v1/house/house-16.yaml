# aif scene random --family house --seed 16 --min-gap 0.8 --min-separation 3
# floor covered 0.0504; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.12, height: 9.3, wall_thickness: 0.1, wall_height: 0.5}
home: [7.601, 4.726]
object: [4.56, 7.89]
obstacles:
  - {center: [3.685, 0.728], size: [0.088, 1.536], height: 0.5, yaw_deg: 0.0}
  - {center: [3.685, 3.054], size: [0.088, 1.432], height: 0.5, yaw_deg: 0.0}
  - {center: [3.685, 5.989], size: [0.088, 2.702], height: 0.5, yaw_deg: 0.0}
  - {center: [3.685, 8.75], size: [0.088, 1.18], height: 0.5, yaw_deg: 0.0}
  - {center: [6.719, 0.367], size: [0.088, 0.814], height: 0.5, yaw_deg: 0.0}
  - {center: [6.719, 2.466], size: [0.088, 1.692], height: 0.5, yaw_deg: 0.0}
  - {center: [6.719, 6.824], size: [0.088, 5.032], height: 0.5, yaw_deg: 0.0}
  - {center: [0.358, 2.952], size: [0.796, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [3.104, 2.952], size: [3.088, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [6.3, 2.952], size: [1.772, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [9.127, 2.952], size: [2.066, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [2.087, 6.162], size: [4.254, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [6.723, 6.162], size: [3.258, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [9.741, 6.162], size: [0.838, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [7.928, 0.621], size: [0.494, 1.242], height: 0.73, yaw_deg: 0.0}
  - {center: [5.068, 4.568], size: [0.568, 0.858], height: 0.45, yaw_deg: 104.0}
  - {center: [8.673, 4.684], size: [1.086, 0.474], height: 0.86, yaw_deg: 101.2}
  - {center: [8.711, 8.662], size: [0.474, 1.276], height: 0.48, yaw_deg: 0.0}
