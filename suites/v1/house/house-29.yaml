# aif scene random --family house --seed 29 --min-gap 0.8 --min-separation 3
# floor covered 0.0818; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.06, height: 9.34, wall_thickness: 0.1, wall_height: 0.5}
home: [6.524, 8.735]
object: [5.106, 2.031]
obstacles:
  - {center: [3.112, 2.302], size: [0.098, 4.684], height: 0.5, yaw_deg: 0.0}
  - {center: [3.112, 6.375], size: [0.098, 1.678], height: 0.5, yaw_deg: 0.0}
  - {center: [3.112, 8.723], size: [0.098, 1.314], height: 0.5, yaw_deg: 0.0}
  - {center: [5.937, 0.664], size: [0.098, 1.408], height: 0.5, yaw_deg: 0.0}
  - {center: [5.937, 2.822], size: [0.098, 0.988], height: 0.5, yaw_deg: 0.0}
  - {center: [5.937, 5.57], size: [0.098, 2.744], height: 0.5, yaw_deg: 0.0}
  - {center: [5.937, 8.59], size: [0.098, 1.58], height: 0.5, yaw_deg: 0.0}
  - {center: [0.671, 2.836], size: [1.422, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [3.108, 2.836], size: [1.624, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [6.963, 2.836], size: [4.274, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [0.869, 6.279], size: [1.818, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [3.34, 6.279], size: [1.292, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [5.874, 6.279], size: [1.804, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [8.43, 6.279], size: [1.34, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [1.406, 0.328], size: [0.816, 0.656], height: 0.58, yaw_deg: 0.0}
  - {center: [7.265, 0.738], size: [0.526, 1.476], height: 0.8, yaw_deg: 0.0}
  - {center: [0.247, 4.945], size: [0.494, 0.904], height: 0.71, yaw_deg: 0.0}
  - {center: [8.518, 4.843], size: [1.084, 0.81], height: 0.52, yaw_deg: 0.0}
  - {center: [0.415, 7.872], size: [0.83, 0.986], height: 0.84, yaw_deg: 0.0}
  - {center: [2.007, 8.805], size: [0.39, 1.07], height: 0.88, yaw_deg: 0.0}
  - {center: [4.179, 8.88], size: [0.398, 0.92], height: 0.47, yaw_deg: 0.0}
