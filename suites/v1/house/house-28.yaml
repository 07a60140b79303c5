# aif scene random --family house --seed 28 --min-gap 0.8 --min-separation 3
# floor covered 0.0880; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.7, height: 9.46, wall_thickness: 0.1, wall_height: 0.5}
home: [5.228, 1.587]
object: [8.774, 1.369]
obstacles:
  - {center: [3.03, 0.733], size: [0.096, 1.546], height: 0.5, yaw_deg: 0.0}
  - {center: [3.03, 3.776], size: [0.096, 2.616], height: 0.5, yaw_deg: 0.0}
  - {center: [3.03, 6.995], size: [0.096, 2.27], height: 0.5, yaw_deg: 0.0}
  - {center: [3.03, 9.274], size: [0.096, 0.452], height: 0.5, yaw_deg: 0.0}
  - {center: [6.346, 3.837], size: [0.096, 7.754], height: 0.5, yaw_deg: 0.0}
  - {center: [6.346, 9.1], size: [0.096, 0.8], height: 0.5, yaw_deg: 0.0}
  - {center: [0.209, 3.336], size: [0.498, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [3.135, 3.336], size: [3.382, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [6.197, 3.336], size: [1.222, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [8.758, 3.336], size: [1.964, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [0.188, 6.513], size: [0.456, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [2.957, 6.513], size: [3.33, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [6.76, 6.513], size: [2.444, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [9.243, 6.513], size: [0.994, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [1.78, 1.494], size: [0.506, 0.936], height: 0.58, yaw_deg: 159.9}
  - {center: [4.781, 0.438], size: [1.012, 0.876], height: 0.84, yaw_deg: 0.0}
  - {center: [7.472, 0.7], size: [0.48, 1.4], height: 0.85, yaw_deg: 0.0}
  - {center: [0.315, 4.904], size: [0.63, 0.846], height: 0.51, yaw_deg: 0.0}
  - {center: [4.77, 5.078], size: [0.498, 0.966], height: 0.52, yaw_deg: 33.7}
  - {center: [9.154, 5.124], size: [1.092, 0.548], height: 0.87, yaw_deg: 0.0}
  - {center: [1.115, 9.008], size: [0.462, 0.904], height: 0.84, yaw_deg: 0.0}
  - {center: [4.563, 9.157], size: [1.33, 0.606], height: 0.56, yaw_deg: 0.0}
  - {center: [8.383, 7.942], size: [0.36, 0.846], height: 0.86, yaw_deg: 70.9}
