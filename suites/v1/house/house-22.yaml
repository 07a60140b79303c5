# aif scene random --family house --seed 22 --min-gap 0.8 --min-separation 3
# floor covered 0.0805; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.88, height: 10.9, wall_thickness: 0.1, wall_height: 0.5}
home: [3.867, 2.633]
object: [8.291, 1.846]
obstacles:
  - {center: [2.823, 0.293], size: [0.104, 0.666], height: 0.5, yaw_deg: 0.0}
  - {center: [2.823, 2.801], size: [0.104, 2.498], height: 0.5, yaw_deg: 0.0}
  - {center: [2.823, 6.95], size: [0.104, 4.164], height: 0.5, yaw_deg: 0.0}
  - {center: [2.823, 10.362], size: [0.104, 1.156], height: 0.5, yaw_deg: 0.0}
  - {center: [6.167, 2.343], size: [0.104, 4.766], height: 0.5, yaw_deg: 0.0}
  - {center: [6.167, 8.305], size: [0.104, 5.27], height: 0.5, yaw_deg: 0.0}
  - {center: [9.123, 0.941], size: [0.104, 1.962], height: 0.5, yaw_deg: 0.0}
  - {center: [9.123, 3.34], size: [0.104, 1.104], height: 0.5, yaw_deg: 0.0}
  - {center: [9.123, 6.586], size: [0.104, 3.844], height: 0.5, yaw_deg: 0.0}
  - {center: [9.123, 10.109], size: [0.104, 1.662], height: 0.5, yaw_deg: 0.0}
  - {center: [0.644, 3.471], size: [1.368, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [3.001, 3.471], size: [1.474, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [7.537, 3.471], size: [5.682, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [11.637, 3.471], size: [0.566, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [0.525, 7.413], size: [1.13, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [3.172, 7.413], size: [2.3, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [6.095, 7.413], size: [1.862, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [9.883, 7.413], size: [4.074, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [0.176, 1.815], size: [0.352, 0.934], height: 0.56, yaw_deg: 0.0}
  - {center: [4.067, 0.664], size: [0.55, 1.328], height: 0.42, yaw_deg: 0.0}
  - {center: [11.583, 1.389], size: [0.594, 1.016], height: 0.74, yaw_deg: 0.0}
  - {center: [0.356, 6.101], size: [0.712, 0.844], height: 0.64, yaw_deg: 0.0}
  - {center: [10.689, 5.508], size: [1.044, 0.478], height: 0.49, yaw_deg: 78.7}
  - {center: [0.539, 9.521], size: [1.078, 0.742], height: 0.62, yaw_deg: 0.0}
  - {center: [4.667, 10.579], size: [1.174, 0.642], height: 0.74, yaw_deg: 0.0}
  - {center: [7.706, 8.81], size: [0.67, 0.47], height: 0.7, yaw_deg: 110.2}
  - {center: [7.724, 10.474], size: [0.712, 0.852], height: 0.81, yaw_deg: 0.0}
  - {center: [10.524, 10.263], size: [0.552, 1.274], height: 0.75, yaw_deg: 0.0}
