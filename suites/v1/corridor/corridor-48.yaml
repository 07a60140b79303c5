# aif scene random --family corridor --seed 48 --min-gap 0.8 --min-separation 3
# floor covered 0.0484; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.48, height: 3.65, wall_thickness: 0.1, wall_height: 0.5}
home: [0.598, 1.904]
object: [8.892, 1.627]
obstacles:
  - {center: [0.327, 1.069], size: [0.734, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [2.158, 1.069], size: [1.168, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [4.04, 1.069], size: [0.816, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [6.329, 1.069], size: [1.918, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [8.833, 1.069], size: [1.374, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [0.141, 2.455], size: [0.362, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [1.797, 2.455], size: [1.31, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [3.871, 2.455], size: [0.922, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [6.483, 2.455], size: [2.318, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [8.984, 2.455], size: [1.072, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [1.974, 0.538], size: [0.094, 1.156], height: 0.5, yaw_deg: 0.0}
  - {center: [4.03, 0.538], size: [0.094, 1.156], height: 0.5, yaw_deg: 0.0}
  - {center: [6.3420000000000005, 0.538], size: [0.094, 1.156], height: 0.5, yaw_deg: 0.0}
  - {center: [1.602, 3.049], size: [0.094, 1.282], height: 0.5, yaw_deg: 0.0}
  - {center: [3.8760000000000003, 3.049], size: [0.094, 1.282], height: 0.5, yaw_deg: 0.0}
  - {center: [5.83, 3.049], size: [0.094, 1.282], height: 0.5, yaw_deg: 0.0}
