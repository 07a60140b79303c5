# aif scene random --family house --seed 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0659; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.48, height: 9.1, wall_thickness: 0.1, wall_height: 0.5}
home: [0.811, 7.557]
object: [7.985, 5.472]
obstacles:
  - {center: [3.711, 0.411], size: [0.118, 0.902], height: 0.5, yaw_deg: 0.0}
  - {center: [3.711, 2.875], size: [0.118, 2.062], height: 0.5, yaw_deg: 0.0}
  - {center: [3.711, 6.994], size: [0.118, 4.292], height: 0.5, yaw_deg: 0.0}
  - {center: [6.693, 0.641], size: [0.118, 1.362], height: 0.5, yaw_deg: 0.0}
  - {center: [6.693, 3.339], size: [0.118, 2.286], height: 0.5, yaw_deg: 0.0}
  - {center: [6.693, 6.078], size: [0.118, 1.284], height: 0.5, yaw_deg: 0.0}
  - {center: [6.693, 8.359], size: [0.118, 1.562], height: 0.5, yaw_deg: 0.0}
  - {center: [0.714, 2.853], size: [1.508, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.741, 2.853], size: [2.67, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [8.275, 2.853], size: [4.49, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [0.923, 6.086], size: [1.926, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.965, 6.086], size: [2.162, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [7.343, 6.086], size: [2.63, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [10.066, 6.086], size: [0.908, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [5.235, 0.263], size: [0.92, 0.526], height: 0.46, yaw_deg: 0.0}
  - {center: [9.957, 1.144], size: [1.046, 0.658], height: 0.79, yaw_deg: 0.0}
  - {center: [1.422, 4.642], size: [0.378, 1.016], height: 0.7, yaw_deg: 113.1}
  - {center: [8.998, 4.452], size: [1.122, 0.512], height: 0.85, yaw_deg: 170.7}
  - {center: [2.089, 7.431], size: [0.494, 0.794], height: 0.61, yaw_deg: 126.4}
  - {center: [9.073, 8.769], size: [0.602, 0.662], height: 0.56, yaw_deg: 0.0}
