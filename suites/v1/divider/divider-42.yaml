# aif scene random --family divider --seed 42 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0431; 8 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.308, 0.781]
object: [3.328, 4.112]
obstacles:
  - {center: [2.114, 3.333], size: [4.308, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [5.616, 3.333], size: [0.848, 0.086], height: 0.5, yaw_deg: 0.0}
  - {center: [3.12, 2.087], size: [0.96, 0.406], height: 0.83, yaw_deg: 172.7}
  - {center: [3.388, 5.668], size: [0.452, 0.664], height: 0.59, yaw_deg: 0.0}
  - {center: [1.264, 5.528], size: [0.49, 0.944], height: 0.87, yaw_deg: 0.0}
