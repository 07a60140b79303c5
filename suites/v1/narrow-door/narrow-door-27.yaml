# aif scene random --family narrow-door --seed 27 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0672; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.472, 3.463]
object: [3.641, 1.049]
obstacles:
  - {center: [3.088, 1.19], size: [0.09, 2.46], height: 0.5, yaw_deg: 0.0}
  - {center: [3.088, 4.562], size: [0.09, 2.956], height: 0.5, yaw_deg: 0.0}
  - {center: [1.812, 5.397], size: [0.464, 1.206], height: 0.45, yaw_deg: 0.0}
  - {center: [0.466, 2.127], size: [0.932, 0.524], height: 0.69, yaw_deg: 0.0}
  - {center: [4.331, 0.221], size: [0.796, 0.442], height: 0.87, yaw_deg: 0.0}
  - {center: [4.628, 4.074], size: [0.588, 0.854], height: 0.56, yaw_deg: 79.9}
