# aif scene random --family narrow-door --seed 17 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0691; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.048, 1.308]
object: [3.75, 4.122]
obstacles:
  - {center: [3.111, 0.816], size: [0.1, 1.712], height: 0.5, yaw_deg: 0.0}
  - {center: [3.111, 4.195], size: [0.1, 3.69], height: 0.5, yaw_deg: 0.0}
  - {center: [0.223, 1.446], size: [0.446, 1.186], height: 0.67, yaw_deg: 0.0}
  - {center: [1.235, 3.427], size: [1.21, 0.416], height: 0.68, yaw_deg: 89.2}
  - {center: [5.038, 0.396], size: [0.318, 0.792], height: 0.5, yaw_deg: 0.0}
  - {center: [5.349, 2.394], size: [1.302, 0.528], height: 0.56, yaw_deg: 0.0}
