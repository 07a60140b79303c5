# aif scene random --family narrow-door --seed 33 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0555; 4 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.374, 2.863]
object: [5.153, 5.106]
obstacles:
  - {center: [3.176, 0.331], size: [0.094, 0.742], height: 0.5, yaw_deg: 0.0}
  - {center: [3.176, 3.689], size: [0.094, 4.702], height: 0.5, yaw_deg: 0.0}
  - {center: [0.638, 4.543], size: [1.276, 0.434], height: 0.68, yaw_deg: 0.0}
  - {center: [4.978, 0.548], size: [0.43, 1.096], height: 0.58, yaw_deg: 0.0}
  - {center: [5.778, 3.011], size: [0.444, 0.956], height: 0.5, yaw_deg: 0.0}
