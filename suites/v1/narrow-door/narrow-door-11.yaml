# aif scene random --family narrow-door --seed 11 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0543; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.576, 3.088]
object: [4.269, 3.659]
obstacles:
  - {center: [2.52, 1.708], size: [0.098, 3.496], height: 0.5, yaw_deg: 0.0}
  - {center: [2.52, 5.053], size: [0.098, 1.974], height: 0.5, yaw_deg: 0.0}
  - {center: [0.695, 1.953], size: [1.39, 0.484], height: 0.85, yaw_deg: 0.0}
  - {center: [0.215, 4.497], size: [0.43, 1.094], height: 0.43, yaw_deg: 0.0}
  - {center: [5.553, 1.847], size: [0.894, 0.406], height: 0.61, yaw_deg: 0.0}
