# aif scene random --family narrow-door --seed 44 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0652; 3 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.038, 3.376]
object: [5.114, 5.209]
obstacles:
  - {center: [3.187, 1.814], size: [0.11, 3.708], height: 0.5, yaw_deg: 0.0}
  - {center: [3.187, 5.173], size: [0.11, 1.734], height: 0.5, yaw_deg: 0.0}
  - {center: [1.178, 5.49], size: [0.392, 1.02], height: 0.6, yaw_deg: 0.0}
  - {center: [1.754, 1.968], size: [1.06, 0.51], height: 0.78, yaw_deg: 134.5}
  - {center: [4.669, 3.242], size: [1.174, 0.416], height: 0.89, yaw_deg: 94.9}
  - {center: [4.768, 0.49], size: [0.394, 0.98], height: 0.61, yaw_deg: 0.0}
