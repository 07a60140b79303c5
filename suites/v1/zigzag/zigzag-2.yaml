# aif scene random --family zigzag --seed 2 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0315; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [0.655, 1.633]
object: [4.67, 1.312]
obstacles:
  - {center: [1.883, 2.566], size: [0.11, 5.212], height: 0.5, yaw_deg: 0.0}
  - {center: [3.865, 3.457], size: [0.11, 5.166], height: 0.5, yaw_deg: 0.0}
