# aif scene random --family divider --seed 5 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0462; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [2.433, 4.94]
object: [4.203, 1.948]
obstacles:
  - {center: [1.315, 2.949], size: [2.71, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [4.756, 2.949], size: [2.568, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [1.553, 1.598], size: [0.634, 0.982], height: 0.71, yaw_deg: 64.9}
  - {center: [3.859, 5.794], size: [1.226, 0.412], height: 0.65, yaw_deg: 0.0}
