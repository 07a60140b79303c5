# aif scene random --family corridor --seed 40 --min-gap 0.8 --min-separation 3
# floor covered 0.0560; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.446, height: 8.74, wall_thickness: 0.1, wall_height: 0.5}
home: [1.842, 0.748]
object: [1.807, 7.967]
obstacles:
  - {center: [1.153, 0.293], size: [0.106, 0.666], height: 0.5, yaw_deg: 0.0}
  - {center: [1.153, 2.178], size: [0.106, 1.148], height: 0.5, yaw_deg: 0.0}
  - {center: [1.153, 4.149], size: [0.106, 0.866], height: 0.5, yaw_deg: 0.0}
  - {center: [1.153, 6.256], size: [0.106, 1.66], height: 0.5, yaw_deg: 0.0}
  - {center: [1.153, 8.338], size: [0.106, 0.884], height: 0.5, yaw_deg: 0.0}
  - {center: [2.399, 0.178], size: [0.106, 0.436], height: 0.5, yaw_deg: 0.0}
  - {center: [2.399, 2.077], size: [0.106, 1.366], height: 0.5, yaw_deg: 0.0}
  - {center: [2.399, 4.195], size: [0.106, 1.046], height: 0.5, yaw_deg: 0.0}
  - {center: [2.399, 6.158], size: [0.106, 0.964], height: 0.5, yaw_deg: 0.0}
  - {center: [2.399, 8.137], size: [0.106, 1.286], height: 0.5, yaw_deg: 0.0}
  - {center: [0.583, 1.872], size: [1.246, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [0.583, 4.046], size: [1.246, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [0.583, 6.136], size: [1.246, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.916, 1.924], size: [1.14, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.916, 4.08], size: [1.14, 0.106], height: 0.5, yaw_deg: 0.0}
  - {center: [2.916, 6.138], size: [1.14, 0.106], height: 0.5, yaw_deg: 0.0}
