# aif scene random --family corridor --seed 49 --min-gap 0.8 --min-separation 3
# floor covered 0.0655; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 8.18, height: 3.368, wall_thickness: 0.1, wall_height: 0.5}
home: [7.232, 1.564]
object: [0.713, 1.567]
obstacles:
  - {center: [0.278, 1.006], size: [0.636, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [1.905, 1.006], size: [0.89, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [3.87, 1.006], size: [1.32, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [5.8, 1.006], size: [0.744, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [7.611, 1.006], size: [1.218, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [0.141, 2.128], size: [0.362, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [1.876, 2.128], size: [1.296, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [3.865, 2.128], size: [0.826, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [5.876, 2.128], size: [1.524, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [7.864, 2.128], size: [0.712, 0.112], height: 0.5, yaw_deg: 0.0}
  - {center: [1.784, 0.511], size: [0.112, 1.102], height: 0.5, yaw_deg: 0.0}
  - {center: [4.094, 0.511], size: [0.112, 1.102], height: 0.5, yaw_deg: 0.0}
  - {center: [5.766, 0.511], size: [0.112, 1.102], height: 0.5, yaw_deg: 0.0}
  - {center: [1.658, 2.74], size: [0.112, 1.336], height: 0.5, yaw_deg: 0.0}
  - {center: [3.886, 2.74], size: [0.112, 1.336], height: 0.5, yaw_deg: 0.0}
  - {center: [5.890000000000001, 2.74], size: [0.112, 1.336], height: 0.5, yaw_deg: 0.0}
