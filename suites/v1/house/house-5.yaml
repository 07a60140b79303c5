# aif scene random --family house --seed 5 --min-gap 0.8 --min-separation 3
# floor covered 0.0555; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.44, height: 10.32, wall_thickness: 0.1, wall_height: 0.5}
home: [7.597, 9.707]
object: [2.949, 5.767]
obstacles:
  - {center: [3.642, 0.301], size: [0.1, 0.682], height: 0.5, yaw_deg: 0.0}
  - {center: [3.642, 3.409], size: [0.1, 3.962], height: 0.5, yaw_deg: 0.0}
  - {center: [3.642, 8.343], size: [0.1, 4.034], height: 0.5, yaw_deg: 0.0}
  - {center: [6.919, 0.653], size: [0.1, 1.386], height: 0.5, yaw_deg: 0.0}
  - {center: [6.919, 3.36], size: [0.1, 2.4], height: 0.5, yaw_deg: 0.0}
  - {center: [6.919, 7.016], size: [0.1, 3.08], height: 0.5, yaw_deg: 0.0}
  - {center: [6.919, 9.836], size: [0.1, 1.048], height: 0.5, yaw_deg: 0.0}
  - {center: [0.721, 3.319], size: [1.522, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [3.516, 3.319], size: [2.168, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [7.166, 3.319], size: [3.348, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [10.124, 3.319], size: [0.712, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [0.24, 7.211], size: [0.56, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [4.921, 7.211], size: [7.194, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [9.908, 7.211], size: [1.144, 0.1], height: 0.5, yaw_deg: 0.0}
  - {center: [0.711, 5.211], size: [1.422, 0.574], height: 0.54, yaw_deg: 0.0}
  - {center: [5.098, 5.12], size: [0.588, 1.33], height: 0.82, yaw_deg: 152.9}
  - {center: [1.368, 9.908], size: [0.592, 0.824], height: 0.62, yaw_deg: 0.0}
  - {center: [5.102, 9.7], size: [0.528, 1.24], height: 0.71, yaw_deg: 0.0}
