# aif scene random --family narrow-door --seed 16 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0421; 2 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [5.29, 4.373]
object: [1.93, 4.195]
obstacles:
  - {center: [2.673, 2.154], size: [0.084, 4.388], height: 0.5, yaw_deg: 0.0}
  - {center: [2.673, 5.511], size: [0.084, 1.058], height: 0.5, yaw_deg: 0.0}
  - {center: [1.444, 0.367], size: [0.654, 0.734], height: 0.6, yaw_deg: 0.0}
  - {center: [1.464, 2.508], size: [0.644, 0.464], height: 0.69, yaw_deg: 90.7}
  - {center: [4.561, 3.455], size: [0.576, 0.516], height: 0.63, yaw_deg: 1.9}
