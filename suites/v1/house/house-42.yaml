# aif scene random --family house --seed 42 --min-gap 0.8 --min-separation 3
# floor covered 0.0735; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.24, height: 9.8, wall_thickness: 0.1, wall_height: 0.5}
home: [5.208, 4.593]
object: [2.148, 4.517]
obstacles:
  - {center: [3.561, 0.58], size: [0.1, 1.24], height: 0.5, yaw_deg: 0.0}
  - {center: [3.561, 5.402], size: [0.1, 6.428], height: 0.5, yaw_deg: 0.0}
  - {center: [3.561, 9.625], size: [0.1, 0.43], height: 0.5, yaw_deg: 0.0}
  - {center: [6.508, 0.436], size: [0.1, 0.952], height: 0.5, yaw_deg: 0.0}
  - {center: [6.508, 3.113], size: [0.1, 2.778], height: 0.5, yaw_deg: 0.0}
  - {center: [6.508, 7.077], size: [0.1, 3.202], height: 0.5, yaw_deg: 0.0}
  - {center: [6.508, 9.644], size: [0.1, 0.392], height: 0.5, yaw_deg: 0.0}
  - {center: [0.877, 3.028], size: [1.834, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.66, 3.028], size: [2.092, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [7.185, 3.028], size: [3.362, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [10.022, 3.028], size: [0.516, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [0.572, 6.301], size: [1.224, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.491, 6.301], size: [2.77, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [8.055, 6.301], size: [4.45, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [1.481, 0.208], size: [1.182, 0.416], height: 0.63, yaw_deg: 0.0}
  - {center: [0.299, 1.744], size: [0.598, 0.852], height: 0.66, yaw_deg: 0.0}
  - {center: [8.237, 1.531], size: [1.542, 0.534], height: 0.62, yaw_deg: 9.4}
  - {center: [8.352, 4.661], size: [1.192, 0.754], height: 0.81, yaw_deg: 54.4}
  - {center: [0.696, 7.935], size: [1.392, 0.536], height: 0.54, yaw_deg: 0.0}
  - {center: [5.117, 8.048], size: [0.5, 0.72], height: 0.72, yaw_deg: 176.0}
  - {center: [7.797, 9.322], size: [0.428, 0.956], height: 0.48, yaw_deg: 0.0}
