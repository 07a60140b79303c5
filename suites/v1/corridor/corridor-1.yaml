# aif scene random --family corridor --seed 1 --min-gap 0.8 --min-separation 3
# floor covered 0.0573; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.42, height: 9.22, wall_thickness: 0.1, wall_height: 0.5}
home: [1.518, 0.933]
object: [1.56, 8.249]
obstacles:
  - {center: [0.965, 0.161], size: [0.102, 0.402], height: 0.5, yaw_deg: 0.0}
  - {center: [0.965, 1.947], size: [0.102, 1.398], height: 0.5, yaw_deg: 0.0}
  - {center: [0.965, 4.021], size: [0.102, 0.862], height: 0.5, yaw_deg: 0.0}
  - {center: [0.965, 5.75], size: [0.102, 0.904], height: 0.5, yaw_deg: 0.0}
  - {center: [0.965, 8.155], size: [0.102, 2.21], height: 0.5, yaw_deg: 0.0}
  - {center: [2.131, 0.511], size: [0.102, 1.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.131, 2.568], size: [0.102, 1.392], height: 0.5, yaw_deg: 0.0}
  - {center: [2.131, 4.59], size: [0.102, 0.944], height: 0.5, yaw_deg: 0.0}
  - {center: [2.131, 6.503], size: [0.102, 1.01], height: 0.5, yaw_deg: 0.0}
  - {center: [2.131, 8.582], size: [0.102, 1.356], height: 0.5, yaw_deg: 0.0}
  - {center: [0.488, 2.132], size: [1.056, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.488, 4.0], size: [1.056, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.488, 5.818], size: [1.056, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.77, 2.29], size: [1.38, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.77, 4.462], size: [1.38, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.77, 6.292], size: [1.38, 0.102], height: 0.5, yaw_deg: 0.0}
