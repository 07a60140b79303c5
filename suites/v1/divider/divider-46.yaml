# aif scene random --family divider --seed 46 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0497; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.965, 0.756]
object: [5.412, 3.764]
obstacles:
  - {center: [0.349, 2.568], size: [0.778, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [3.819, 2.568], size: [4.442, 0.11], height: 0.5, yaw_deg: 0.0}
  - {center: [0.583, 1.02], size: [1.166, 0.414], height: 0.75, yaw_deg: 0.0}
  - {center: [3.71, 4.415], size: [1.202, 0.422], height: 0.46, yaw_deg: 175.4}
  - {center: [0.384, 4.84], size: [0.768, 0.404], height: 0.77, yaw_deg: 0.0}
