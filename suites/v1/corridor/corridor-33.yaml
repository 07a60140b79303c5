# aif scene random --family corridor --seed 33 --min-gap 0.8 --min-separation 3
# floor covered 0.0600; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.468, height: 8.6, wall_thickness: 0.1, wall_height: 0.5}
home: [1.791, 7.923]
object: [1.792, 0.533]
obstacles:
  - {center: [1.223, 0.289], size: [0.102, 0.658], height: 0.5, yaw_deg: 0.0}
  - {center: [1.223, 2.338], size: [0.102, 1.62], height: 0.5, yaw_deg: 0.0}
  - {center: [1.223, 4.461], size: [0.102, 0.878], height: 0.5, yaw_deg: 0.0}
  - {center: [1.223, 6.307], size: [0.102, 1.026], height: 0.5, yaw_deg: 0.0}
  - {center: [1.223, 8.198], size: [0.102, 0.884], height: 0.5, yaw_deg: 0.0}
  - {center: [2.375, 0.132], size: [0.102, 0.344], height: 0.5, yaw_deg: 0.0}
  - {center: [2.375, 1.615], size: [0.102, 0.65], height: 0.5, yaw_deg: 0.0}
  - {center: [2.375, 3.476], size: [0.102, 1.304], height: 0.5, yaw_deg: 0.0}
  - {center: [2.375, 5.829], size: [0.102, 1.702], height: 0.5, yaw_deg: 0.0}
  - {center: [2.375, 8.066], size: [0.102, 1.148], height: 0.5, yaw_deg: 0.0}
  - {center: [0.617, 1.992], size: [1.314, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.617, 4.324], size: [1.314, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [0.617, 6.42], size: [1.314, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.916, 1.672], size: [1.184, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.916, 3.668], size: [1.184, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.916, 5.726], size: [1.184, 0.102], height: 0.5, yaw_deg: 0.0}
