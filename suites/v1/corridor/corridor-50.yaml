# aif scene random --family corridor --seed 50 --min-gap 0.8 --min-separation 3
# floor covered 0.0600; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.0, height: 3.266, wall_thickness: 0.1, wall_height: 0.5}
home: [9.074, 1.566]
object: [0.532, 1.601]
obstacles:
  - {center: [0.186, 0.989], size: [0.452, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [1.978, 0.989], size: [1.176, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [4.21, 0.989], size: [1.64, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [6.358, 0.989], size: [0.904, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [8.225, 0.989], size: [0.942, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [9.861, 0.989], size: [0.358, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [0.192, 2.177], size: [0.464, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [1.758, 2.177], size: [0.788, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [3.4, 2.177], size: [0.84, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [5.829, 2.177], size: [2.038, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [8.193, 2.177], size: [0.722, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [9.715, 2.177], size: [0.65, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [2.252, 0.502], size: [0.11, 1.084], height: 0.5, yaw_deg: 0.0}
  - {center: [4.545999999999999, 0.502], size: [0.11, 1.084], height: 0.5, yaw_deg: 0.0}
  - {center: [6.475999999999999, 0.502], size: [0.11, 1.084], height: 0.5, yaw_deg: 0.0}
  - {center: [8.133999999999999, 0.502], size: [0.11, 1.084], height: 0.5, yaw_deg: 0.0}
  - {center: [1.798, 2.714], size: [0.11, 1.184], height: 0.5, yaw_deg: 0.0}
  - {center: [3.474, 2.714], size: [0.11, 1.184], height: 0.5, yaw_deg: 0.0}
  - {center: [5.836, 2.714], size: [0.11, 1.184], height: 0.5, yaw_deg: 0.0}
  - {center: [8.136, 2.714], size: [0.11, 1.184], height: 0.5, yaw_deg: 0.0}
