# aif scene random --family corridor --seed 44 --min-gap 0.8 --min-separation 3
# floor covered 0.0434; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.658, height: 8.4, wall_thickness: 0.1, wall_height: 0.5}
home: [1.926, 0.903]
object: [1.937, 7.608]
obstacles:
  - {center: [1.331, 0.407], size: [0.082, 0.894], height: 0.5, yaw_deg: 0.0}
  - {center: [1.331, 2.443], size: [0.082, 1.446], height: 0.5, yaw_deg: 0.0}
  - {center: [1.331, 4.328], size: [0.082, 0.6], height: 0.5, yaw_deg: 0.0}
  - {center: [1.331, 6.122], size: [0.082, 1.296], height: 0.5, yaw_deg: 0.0}
  - {center: [1.331, 8.044], size: [0.082, 0.792], height: 0.5, yaw_deg: 0.0}
  - {center: [2.577, 0.163], size: [0.082, 0.406], height: 0.5, yaw_deg: 0.0}
  - {center: [2.577, 1.65], size: [0.082, 0.704], height: 0.5, yaw_deg: 0.0}
  - {center: [2.577, 3.657], size: [0.082, 1.422], height: 0.5, yaw_deg: 0.0}
  - {center: [2.577, 6.18], size: [0.082, 1.924], height: 0.5, yaw_deg: 0.0}
  - {center: [2.577, 8.269], size: [0.082, 0.342], height: 0.5, yaw_deg: 0.0}
  - {center: [0.666, 2.134], size: [1.412, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [0.666, 4.322], size: [1.412, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [0.666, 6.42], size: [1.412, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [3.117, 1.74], size: [1.162, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [3.117, 3.526], size: [1.162, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [3.117, 5.901999999999999], size: [1.162, 0.082], height: 0.5, yaw_deg: 0.0}
