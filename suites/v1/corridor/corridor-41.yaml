# aif scene random --family corridor --seed 41 --min-gap 0.8 --min-separation 3
# floor covered 0.0646; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.704, height: 8.52, wall_thickness: 0.1, wall_height: 0.5}
home: [1.783, 0.961]
object: [1.782, 7.724]
obstacles:
  - {center: [1.189, 0.303], size: [0.118, 0.686], height: 0.5, yaw_deg: 0.0}
  - {center: [1.189, 1.917], size: [0.118, 0.662], height: 0.5, yaw_deg: 0.0}
  - {center: [1.189, 3.815], size: [0.118, 1.17], height: 0.5, yaw_deg: 0.0}
  - {center: [1.189, 5.827], size: [0.118, 0.914], height: 0.5, yaw_deg: 0.0}
  - {center: [1.189, 7.837], size: [0.118, 1.446], height: 0.5, yaw_deg: 0.0}
  - {center: [2.351, 0.126], size: [0.118, 0.332], height: 0.5, yaw_deg: 0.0}
  - {center: [2.351, 1.764], size: [0.118, 1.104], height: 0.5, yaw_deg: 0.0}
  - {center: [2.351, 4.088], size: [0.118, 1.752], height: 0.5, yaw_deg: 0.0}
  - {center: [2.351, 6.425], size: [0.118, 1.178], height: 0.5, yaw_deg: 0.0}
  - {center: [2.351, 8.25], size: [0.118, 0.62], height: 0.5, yaw_deg: 0.0}
  - {center: [0.604, 1.862], size: [1.288, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [0.604, 4.112], size: [1.288, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [0.604, 6.004], size: [1.288, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.018, 2.016], size: [1.452, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.018, 3.872], size: [1.452, 0.118], height: 0.5, yaw_deg: 0.0}
  - {center: [3.018, 6.183999999999999], size: [1.452, 0.118], height: 0.5, yaw_deg: 0.0}
