# aif scene random --family divider --seed 16 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0615; 5 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.387, 1.314]
object: [4.263, 4.695]
obstacles:
  - {center: [0.412, 2.604], size: [0.904, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [3.909, 2.604], size: [4.262, 0.104], height: 0.5, yaw_deg: 0.0}
  - {center: [2.014, 0.658], size: [0.502, 1.316], height: 0.55, yaw_deg: 0.0}
  - {center: [3.036, 4.509], size: [0.982, 0.484], height: 0.63, yaw_deg: 96.9}
  - {center: [0.619, 4.425], size: [1.238, 0.456], height: 0.71, yaw_deg: 0.0}
