# aif scene random --family house --seed 9 --min-gap 0.8 --min-separation 3
# floor covered 0.0489; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.4, height: 9.1, wall_thickness: 0.1, wall_height: 0.5}
home: [7.951, 3.617]
object: [4.173, 6.782]
obstacles:
  - {center: [3.211, 0.761], size: [0.082, 1.602], height: 0.5, yaw_deg: 0.0}
  - {center: [3.211, 2.912], size: [0.082, 1.06], height: 0.5, yaw_deg: 0.0}
  - {center: [3.211, 6.671], size: [0.082, 4.938], height: 0.5, yaw_deg: 0.0}
  - {center: [6.147, 0.386], size: [0.082, 0.852], height: 0.5, yaw_deg: 0.0}
  - {center: [6.147, 2.637], size: [0.082, 1.998], height: 0.5, yaw_deg: 0.0}
  - {center: [6.147, 5.593], size: [0.082, 2.098], height: 0.5, yaw_deg: 0.0}
  - {center: [6.147, 8.327], size: [0.082, 1.626], height: 0.5, yaw_deg: 0.0}
  - {center: [0.66, 2.99], size: [1.4, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [2.943, 2.99], size: [1.574, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [5.807, 2.99], size: [2.602, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [8.748, 2.99], size: [1.384, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [0.316, 5.891], size: [0.712, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [2.861, 5.891], size: [2.59, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [7.228, 5.891], size: [4.424, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [4.516, 0.464], size: [0.74, 0.928], height: 0.59, yaw_deg: 0.0}
  - {center: [9.164, 4.279], size: [0.472, 0.878], height: 0.67, yaw_deg: 0.0}
  - {center: [0.212, 7.653], size: [0.424, 0.918], height: 0.84, yaw_deg: 0.0}
