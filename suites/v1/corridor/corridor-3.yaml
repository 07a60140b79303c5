# aif scene random --family corridor --seed 3 --min-gap 0.8 --min-separation 3
# floor covered 0.0480; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.356, height: 8.88, wall_thickness: 0.1, wall_height: 0.5}
home: [1.652, 0.582]
object: [1.587, 8.237]
obstacles:
  - {center: [0.957, 0.178], size: [0.09, 0.436], height: 0.5, yaw_deg: 0.0}
  - {center: [0.957, 1.778], size: [0.09, 1.0], height: 0.5, yaw_deg: 0.0}
  - {center: [0.957, 4.006], size: [0.09, 1.788], height: 0.5, yaw_deg: 0.0}
  - {center: [0.957, 6.315], size: [0.09, 1.094], height: 0.5, yaw_deg: 0.0}
  - {center: [0.957, 8.322], size: [0.09, 1.196], height: 0.5, yaw_deg: 0.0}
  - {center: [2.219, 0.148], size: [0.09, 0.376], height: 0.5, yaw_deg: 0.0}
  - {center: [2.219, 2.126], size: [0.09, 1.736], height: 0.5, yaw_deg: 0.0}
  - {center: [2.219, 4.374], size: [0.09, 0.832], height: 0.5, yaw_deg: 0.0}
  - {center: [2.219, 6.438], size: [0.09, 1.348], height: 0.5, yaw_deg: 0.0}
  - {center: [2.219, 8.482], size: [0.09, 0.876], height: 0.5, yaw_deg: 0.0}
  - {center: [0.481, 2.012], size: [1.042, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [0.481, 4.3919999999999995], size: [1.042, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [0.481, 6.116], size: [1.042, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [2.785, 2.248], size: [1.222, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [2.785, 4.494], size: [1.222, 0.09], height: 0.5, yaw_deg: 0.0}
  - {center: [2.785, 6.146], size: [1.222, 0.09], height: 0.5, yaw_deg: 0.0}
