# aif scene random --family utrap --seed 33 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0272; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.783, 0.724]
object: [2.282, 3.75]
obstacles:
  - {center: [2.794, 2.728], size: [0.1, 1.9], height: 0.5, yaw_deg: -52.4}
  - {center: [4.013, 2.62], size: [1.658, 0.1], height: 0.5, yaw_deg: -52.4}
  - {center: [2.587, 1.522], size: [1.658, 0.1], height: 0.5, yaw_deg: -52.4}
  - {center: [5.548, 4.434], size: [0.904, 0.522], height: 0.87, yaw_deg: 0.0}
