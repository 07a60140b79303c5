# aif scene random --family corridor --seed 2 --min-gap 0.8 --min-separation 3
# floor covered 0.0502; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.624, height: 9.2, wall_thickness: 0.1, wall_height: 0.5}
home: [1.797, 8.518]
object: [1.883, 0.714]
obstacles:
  - {center: [1.248, 0.134], size: [0.088, 0.348], height: 0.5, yaw_deg: 0.0}
  - {center: [1.248, 1.573], size: [0.088, 0.838], height: 0.5, yaw_deg: 0.0}
  - {center: [1.248, 3.385], size: [0.088, 1.15], height: 0.5, yaw_deg: 0.0}
  - {center: [1.248, 5.264], size: [0.088, 0.8], height: 0.5, yaw_deg: 0.0}
  - {center: [1.248, 6.934], size: [0.088, 0.832], height: 0.5, yaw_deg: 0.0}
  - {center: [1.248, 8.724], size: [0.088, 1.032], height: 0.5, yaw_deg: 0.0}
  - {center: [2.5, 0.374], size: [0.088, 0.828], height: 0.5, yaw_deg: 0.0}
  - {center: [2.5, 2.396], size: [0.088, 1.316], height: 0.5, yaw_deg: 0.0}
  - {center: [2.5, 4.53], size: [0.088, 1.136], height: 0.5, yaw_deg: 0.0}
  - {center: [2.5, 6.59], size: [0.088, 1.024], height: 0.5, yaw_deg: 0.0}
  - {center: [2.5, 8.593], size: [0.088, 1.294], height: 0.5, yaw_deg: 0.0}
  - {center: [0.626, 1.73], size: [1.332, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [0.626, 3.626], size: [1.332, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [0.626, 5.279999999999999], size: [1.332, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [0.626, 7.029999999999999], size: [1.332, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [3.06, 2.084], size: [1.208, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [3.06, 4.352], size: [1.208, 0.088], height: 0.5, yaw_deg: 0.0}
  - {center: [3.06, 6.438000000000001], size: [1.208, 0.088], height: 0.5, yaw_deg: 0.0}
