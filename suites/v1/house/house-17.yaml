# aif scene random --family house --seed 17 --min-gap 0.8 --min-separation 3
# floor covered 0.0727; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.64, height: 10.5, wall_thickness: 0.1, wall_height: 0.5}
home: [4.539, 0.983]
object: [8.53, 9.798]
obstacles:
  - {center: [3.749, 0.845], size: [0.104, 1.77], height: 0.5, yaw_deg: 0.0}
  - {center: [3.749, 3.449], size: [0.104, 1.654], height: 0.5, yaw_deg: 0.0}
  - {center: [3.749, 6.358], size: [0.104, 2.596], height: 0.5, yaw_deg: 0.0}
  - {center: [3.749, 9.499], size: [0.104, 2.082], height: 0.5, yaw_deg: 0.0}
  - {center: [6.938, 0.517], size: [0.104, 1.114], height: 0.5, yaw_deg: 0.0}
  - {center: [6.938, 5.562], size: [0.104, 7.368], height: 0.5, yaw_deg: 0.0}
  - {center: [6.938, 10.343], size: [0.104, 0.394], height: 0.5, yaw_deg: 0.0}
  - {center: [2.171, 3.42], size: [4.422, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [7.292, 3.42], size: [4.012, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [10.435, 3.42], size: [0.49, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [0.813, 6.836], size: [1.706, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [3.752, 6.836], size: [2.28, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [7.06, 6.836], size: [2.388, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [9.919, 6.836], size: [1.522, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [1.504, 1.653], size: [0.598, 1.188], height: 0.79, yaw_deg: 29.0}
  - {center: [9.058, 0.271], size: [1.276, 0.542], height: 0.45, yaw_deg: 0.0}
  - {center: [9.352, 1.963], size: [0.568, 0.788], height: 0.67, yaw_deg: 92.4}
  - {center: [2.267, 5.551], size: [0.802, 0.384], height: 0.59, yaw_deg: 16.1}
  - {center: [5.321, 5.069], size: [0.928, 0.706], height: 0.6, yaw_deg: 170.4}
  - {center: [9.212, 5.348], size: [1.198, 0.41], height: 0.74, yaw_deg: 5.8}
  - {center: [0.534, 8.825], size: [1.068, 0.506], height: 0.6, yaw_deg: 0.0}
  - {center: [5.289, 10.171], size: [1.204, 0.658], height: 0.7, yaw_deg: 0.0}
