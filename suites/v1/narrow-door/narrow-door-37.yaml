# aif scene random --family narrow-door --seed 37 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0696; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.692, 1.987]
object: [0.519, 2.756]
obstacles:
  - {center: [2.942, 0.607], size: [0.104, 1.294], height: 0.5, yaw_deg: 0.0}
  - {center: [2.942, 3.948], size: [0.104, 4.184], height: 0.5, yaw_deg: 0.0}
  - {center: [0.48, 4.352], size: [0.96, 0.366], height: 0.52, yaw_deg: 0.0}
  - {center: [1.534, 0.615], size: [0.45, 1.23], height: 0.62, yaw_deg: 0.0}
  - {center: [4.544, 3.665], size: [0.536, 1.298], height: 0.81, yaw_deg: 137.8}
  - {center: [5.6, 1.57], size: [0.8, 0.438], height: 0.87, yaw_deg: 0.0}
