# aif scene random --family corridor --seed 9 --min-gap 0.8 --min-separation 3
# floor covered 0.0521; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.262, height: 8.26, wall_thickness: 0.1, wall_height: 0.5}
home: [1.509, 7.546]
object: [1.509, 0.552]
obstacles:
  - {center: [0.96, 0.256], size: [0.092, 0.592], height: 0.5, yaw_deg: 0.0}
  - {center: [0.96, 1.996], size: [0.092, 1.012], height: 0.5, yaw_deg: 0.0}
  - {center: [0.96, 4.229], size: [0.092, 1.682], height: 0.5, yaw_deg: 0.0}
  - {center: [0.96, 6.491], size: [0.092, 0.99], height: 0.5, yaw_deg: 0.0}
  - {center: [0.96, 8.08], size: [0.092, 0.44], height: 0.5, yaw_deg: 0.0}
  - {center: [2.066, 0.248], size: [0.092, 0.576], height: 0.5, yaw_deg: 0.0}
  - {center: [2.066, 1.827], size: [0.092, 0.91], height: 0.5, yaw_deg: 0.0}
  - {center: [2.066, 3.773], size: [0.092, 1.186], height: 0.5, yaw_deg: 0.0}
  - {center: [2.066, 5.877], size: [0.092, 1.406], height: 0.5, yaw_deg: 0.0}
  - {center: [2.066, 7.884], size: [0.092, 0.832], height: 0.5, yaw_deg: 0.0}
  - {center: [0.483, 1.768], size: [1.046, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.483, 4.09], size: [1.046, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [0.483, 6.406], size: [1.046, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [2.661, 1.822], size: [1.282, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [2.661, 4.077999999999999], size: [1.282, 0.092], height: 0.5, yaw_deg: 0.0}
  - {center: [2.661, 5.917999999999999], size: [1.282, 0.092], height: 0.5, yaw_deg: 0.0}
