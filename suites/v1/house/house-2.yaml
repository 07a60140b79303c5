# aif scene random --family house --seed 2 --min-gap 0.8 --min-separation 3
# floor covered 0.0674; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.8, height: 10.22, wall_thickness: 0.1, wall_height: 0.5}
home: [5.187, 4.163]
object: [9.293, 9.059]
obstacles:
  - {center: [3.563, 2.209], size: [0.11, 4.498], height: 0.5, yaw_deg: 0.0}
  - {center: [3.563, 6.869], size: [0.11, 2.902], height: 0.5, yaw_deg: 0.0}
  - {center: [3.563, 9.669], size: [0.11, 1.182], height: 0.5, yaw_deg: 0.0}
  - {center: [6.989, 0.322], size: [0.11, 0.724], height: 0.5, yaw_deg: 0.0}
  - {center: [6.989, 3.368], size: [0.11, 3.46], height: 0.5, yaw_deg: 0.0}
  - {center: [6.989, 7.147], size: [0.11, 2.182], height: 0.5, yaw_deg: 0.0}
  - {center: [6.989, 9.636], size: [0.11, 1.248], height: 0.5, yaw_deg: 0.0}
  - {center: [1.038, 3.161], size: [2.156, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [3.706, 3.161], size: [1.532, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [8.074, 3.161], size: [5.532, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [0.734, 6.583], size: [1.548, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [3.866, 6.583], size: [2.8, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [7.242, 6.583], size: [2.1, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [10.011, 6.583], size: [1.658, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [1.607, 1.409], size: [1.07, 0.434], height: 0.71, yaw_deg: 84.2}
  - {center: [5.333, 0.271], size: [1.558, 0.542], height: 0.54, yaw_deg: 0.0}
  - {center: [10.394, 1.213], size: [0.812, 0.45], height: 0.73, yaw_deg: 0.0}
  - {center: [0.78, 7.848], size: [1.56, 0.54], height: 0.68, yaw_deg: 0.0}
  - {center: [5.341, 8.343], size: [1.054, 0.428], height: 0.79, yaw_deg: 116.0}
  - {center: [10.304, 8.026], size: [0.992, 0.682], height: 0.82, yaw_deg: 0.0}
