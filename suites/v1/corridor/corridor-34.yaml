# aif scene random --family corridor --seed 34 --min-gap 0.8 --min-separation 3
# floor covered 0.0479; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 8.7, height: 3.756, wall_thickness: 0.1, wall_height: 0.5}
home: [0.759, 1.971]
object: [8.157, 2.103]
obstacles:
  - {center: [0.218, 1.322], size: [0.516, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [1.888, 1.322], size: [0.936, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [3.619, 1.322], size: [0.75, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [5.203, 1.322], size: [0.742, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [7.595, 1.322], size: [2.29, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [0.258, 2.736], size: [0.596, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [1.999, 2.736], size: [0.938, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [3.849, 2.736], size: [0.85, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [6.203, 2.736], size: [2.078, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [8.484, 2.736], size: [0.512, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [1.734, 0.665], size: [0.096, 1.41], height: 0.5, yaw_deg: 0.0}
  - {center: [3.588, 0.665], size: [0.096, 1.41], height: 0.5, yaw_deg: 0.0}
  - {center: [5.266, 0.665], size: [0.096, 1.41], height: 0.5, yaw_deg: 0.0}
  - {center: [1.798, 3.242], size: [0.096, 1.108], height: 0.5, yaw_deg: 0.0}
  - {center: [3.948, 3.242], size: [0.096, 1.108], height: 0.5, yaw_deg: 0.0}
  - {center: [5.609999999999999, 3.242], size: [0.096, 1.108], height: 0.5, yaw_deg: 0.0}
