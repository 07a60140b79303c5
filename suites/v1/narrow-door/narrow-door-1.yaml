# aif scene random --family narrow-door --seed 1 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0427; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.429, 2.178]
object: [3.665, 5.035]
obstacles:
  - {center: [2.439, 1.393], size: [0.086, 2.866], height: 0.5, yaw_deg: 0.0}
  - {center: [2.439, 4.775], size: [0.086, 2.53], height: 0.5, yaw_deg: 0.0}
  - {center: [0.44, 4.078], size: [0.88, 0.36], height: 0.71, yaw_deg: 0.0}
  - {center: [0.433, 1.184], size: [0.866, 0.318], height: 0.59, yaw_deg: 0.0}
  - {center: [4.583, 0.447], size: [0.574, 0.894], height: 0.5, yaw_deg: 0.0}
