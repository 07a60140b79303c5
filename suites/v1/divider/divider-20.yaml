# aif scene random --family divider --seed 20 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0480; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.793, 0.536]
object: [0.592, 2.091]
obstacles:
  - {center: [3.211, 2.166], size: [0.116, 4.412], height: 0.5, yaw_deg: 0.0}
  - {center: [3.211, 5.619], size: [0.116, 0.842], height: 0.5, yaw_deg: 0.0}
  - {center: [0.228, 4.28], size: [0.456, 0.68], height: 0.81, yaw_deg: 0.0}
  - {center: [1.859, 0.411], size: [0.778, 0.822], height: 0.63, yaw_deg: 0.0}
  - {center: [4.736, 5.823], size: [0.724, 0.354], height: 0.55, yaw_deg: 0.0}
