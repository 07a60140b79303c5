# aif scene random --family corridor --seed 21 --min-gap 0.8 --min-separation 3
# floor covered 0.0534; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.26, height: 3.824, wall_thickness: 0.1, wall_height: 0.5}
home: [8.368, 2.0]
object: [0.655, 1.795]
obstacles:
  - {center: [0.249, 1.195], size: [0.578, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.063, 1.195], size: [1.166, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [3.983, 1.195], size: [0.998, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [6.65, 1.195], size: [2.484, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [9.044, 1.195], size: [0.512, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [0.154, 2.619], size: [0.388, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.38, 2.619], size: [2.308, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [4.731, 2.619], size: [0.786, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [6.963, 2.619], size: [1.818, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [8.99, 2.619], size: [0.62, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.002, 0.604], size: [0.106, 1.288], height: 0.5, yaw_deg: 0.0}
  - {center: [4.154, 0.604], size: [0.106, 1.288], height: 0.5, yaw_deg: 0.0}
  - {center: [5.95, 0.604], size: [0.106, 1.288], height: 0.5, yaw_deg: 0.0}
  - {center: [2.384, 3.215], size: [0.106, 1.298], height: 0.5, yaw_deg: 0.0}
  - {center: [4.616, 3.215], size: [0.106, 1.298], height: 0.5, yaw_deg: 0.0}
  - {center: [6.821999999999999, 3.215], size: [0.106, 1.298], height: 0.5, yaw_deg: 0.0}
