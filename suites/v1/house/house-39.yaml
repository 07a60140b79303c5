# aif scene random --family house --seed 39 --min-gap 0.8 --min-separation 3
# floor covered 0.0755; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 11.56, height: 9.26, wall_thickness: 0.1, wall_height: 0.5}
home: [5.817, 7.462]
object: [2.71, 4.029]
obstacles:
  - {center: [3.61, 2.409], size: [0.094, 4.898], height: 0.5, yaw_deg: 0.0}
  - {center: [3.61, 6.619], size: [0.094, 1.922], height: 0.5, yaw_deg: 0.0}
  - {center: [3.61, 8.92], size: [0.094, 0.76], height: 0.5, yaw_deg: 0.0}
  - {center: [7.859, 0.456], size: [0.094, 0.992], height: 0.5, yaw_deg: 0.0}
  - {center: [7.859, 3.244], size: [0.094, 3.04], height: 0.5, yaw_deg: 0.0}
  - {center: [7.859, 6.518], size: [0.094, 1.92], height: 0.5, yaw_deg: 0.0}
  - {center: [7.859, 8.877], size: [0.094, 0.846], height: 0.5, yaw_deg: 0.0}
  - {center: [0.731, 2.94], size: [1.542, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [3.397, 2.94], size: [1.942, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [7.236, 2.94], size: [3.856, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [10.757, 2.94], size: [1.686, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [2.048, 6.364], size: [4.176, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [6.618, 6.364], size: [3.46, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [10.377, 6.364], size: [2.446, 0.094], height: 0.5, yaw_deg: 0.0}
  - {center: [0.697, 1.364], size: [1.394, 0.466], height: 0.59, yaw_deg: 0.0}
  - {center: [2.471, 0.509], size: [0.528, 1.018], height: 0.81, yaw_deg: 0.0}
  - {center: [5.332, 0.402], size: [0.874, 0.804], height: 0.71, yaw_deg: 0.0}
  - {center: [0.405, 4.297], size: [0.81, 0.41], height: 0.86, yaw_deg: 0.0}
  - {center: [5.775, 4.657], size: [0.502, 1.494], height: 0.62, yaw_deg: 85.6}
  - {center: [11.263, 4.672], size: [0.594, 0.908], height: 0.87, yaw_deg: 0.0}
  - {center: [1.677, 7.629], size: [0.982, 0.336], height: 0.84, yaw_deg: 146.2}
  - {center: [5.356, 8.899], size: [0.79, 0.722], height: 0.5, yaw_deg: 0.0}
  - {center: [9.412, 8.784], size: [0.736, 0.952], height: 0.55, yaw_deg: 0.0}
