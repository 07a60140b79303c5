# aif scene random --family narrow-door --seed 24 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0645; 4 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.741, 1.24]
object: [5.197, 2.222]
obstacles:
  - {center: [2.503, 1.921], size: [0.082, 3.922], height: 0.5, yaw_deg: 0.0}
  - {center: [2.503, 5.262], size: [0.082, 1.556], height: 0.5, yaw_deg: 0.0}
  - {center: [0.623, 4.192], size: [1.246, 0.456], height: 0.46, yaw_deg: 0.0}
  - {center: [0.291, 1.494], size: [0.582, 1.198], height: 0.49, yaw_deg: 0.0}
  - {center: [4.447, 3.485], size: [1.366, 0.456], height: 0.46, yaw_deg: 168.4}
