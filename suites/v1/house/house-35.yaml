# aif scene random --family house --seed 35 --min-gap 0.8 --min-separation 3
# floor covered 0.0732; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.2, height: 9.92, wall_thickness: 0.1, wall_height: 0.5}
home: [8.676, 8.759]
object: [4.456, 0.553]
obstacles:
  - {center: [3.313, 0.236], size: [0.116, 0.552], height: 0.5, yaw_deg: 0.0}
  - {center: [3.313, 2.882], size: [0.116, 2.832], height: 0.5, yaw_deg: 0.0}
  - {center: [3.313, 7.556], size: [0.116, 4.808], height: 0.5, yaw_deg: 0.0}
  - {center: [6.387, 0.548], size: [0.116, 1.176], height: 0.5, yaw_deg: 0.0}
  - {center: [6.387, 4.608], size: [0.116, 5.204], height: 0.5, yaw_deg: 0.0}
  - {center: [6.387, 9.009], size: [0.116, 1.902], height: 0.5, yaw_deg: 0.0}
  - {center: [0.449, 2.977], size: [0.978, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [2.838, 2.977], size: [1.8, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [5.76, 2.977], size: [2.072, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [8.425, 2.977], size: [1.63, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [0.826, 6.651], size: [1.732, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [3.664, 6.651], size: [2.312, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [6.6, 6.651], size: [1.796, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [8.794, 6.651], size: [0.892, 0.116], height: 0.5, yaw_deg: 0.0}
  - {center: [0.627, 1.289], size: [1.254, 0.454], height: 0.9, yaw_deg: 0.0}
  - {center: [7.783, 1.362], size: [1.028, 0.67], height: 0.52, yaw_deg: 0.6}
  - {center: [1.319, 4.969], size: [0.418, 0.724], height: 0.53, yaw_deg: 59.1}
  - {center: [8.987, 4.359], size: [0.426, 0.812], height: 0.56, yaw_deg: 0.0}
  - {center: [0.35, 8.53], size: [0.7, 1.152], height: 0.82, yaw_deg: 0.0}
  - {center: [4.661, 8.328], size: [1.134, 0.552], height: 0.81, yaw_deg: 108.1}
