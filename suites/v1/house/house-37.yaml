# aif scene random --family house --seed 37 --min-gap 0.8 --min-separation 3
# floor covered 0.0605; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.8, height: 10.86, wall_thickness: 0.1, wall_height: 0.5}
home: [5.103, 8.965]
object: [8.851, 1.87]
obstacles:
  - {center: [3.252, 2.516], size: [0.098, 5.112], height: 0.5, yaw_deg: 0.0}
  - {center: [3.252, 7.118], size: [0.098, 2.372], height: 0.5, yaw_deg: 0.0}
  - {center: [3.252, 10.037], size: [0.098, 1.726], height: 0.5, yaw_deg: 0.0}
  - {center: [6.974, 0.211], size: [0.098, 0.502], height: 0.5, yaw_deg: 0.0}
  - {center: [6.974, 3.368], size: [0.098, 4.192], height: 0.5, yaw_deg: 0.0}
  - {center: [6.974, 7.93], size: [0.098, 3.092], height: 0.5, yaw_deg: 0.0}
  - {center: [6.974, 10.628], size: [0.098, 0.544], height: 0.5, yaw_deg: 0.0}
  - {center: [0.882, 3.719], size: [1.844, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [5.854, 3.719], size: [6.16, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [10.362, 3.719], size: [0.956, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [0.897, 6.949], size: [1.874, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [3.862, 6.949], size: [2.16, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [7.624, 6.949], size: [3.72, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [10.618, 6.949], size: [0.444, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [1.677, 2.255], size: [1.002, 0.426], height: 0.77, yaw_deg: 143.6}
  - {center: [10.33, 0.982], size: [0.94, 0.346], height: 0.5, yaw_deg: 0.0}
  - {center: [1.664, 5.214], size: [0.48, 1.27], height: 0.66, yaw_deg: 122.9}
  - {center: [1.663, 9.15], size: [1.198, 0.502], height: 0.89, yaw_deg: 146.5}
  - {center: [5.486, 10.517], size: [0.88, 0.686], height: 0.88, yaw_deg: 0.0}
  - {center: [8.461, 9.206], size: [0.996, 0.76], height: 0.69, yaw_deg: 52.9}
  - {center: [10.28, 8.021], size: [1.04, 0.356], height: 0.8, yaw_deg: 0.0}
