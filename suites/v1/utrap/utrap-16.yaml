# aif scene random --family utrap --seed 16 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0323; 10 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [3.232, 5.264]
object: [2.68, 1.767]
obstacles:
  - {center: [2.972, 2.804], size: [0.104, 1.924], height: 0.5, yaw_deg: 76.9}
  - {center: [2.239, 3.669], size: [1.352, 0.104], height: 0.5, yaw_deg: 76.9}
  - {center: [4.011, 3.256], size: [1.352, 0.104], height: 0.5, yaw_deg: 76.9}
  - {center: [5.759, 3.01], size: [0.482, 0.544], height: 0.77, yaw_deg: 0.0}
  - {center: [2.367, 0.237], size: [0.908, 0.474], height: 0.9, yaw_deg: 0.0}
