# aif scene random --family corridor --seed 42 --min-gap 0.8 --min-separation 3
# floor covered 0.0443; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.564, height: 8.84, wall_thickness: 0.1, wall_height: 0.5}
home: [1.736, 7.879]
object: [1.796, 0.595]
obstacles:
  - {center: [1.149, 0.258], size: [0.082, 0.596], height: 0.5, yaw_deg: 0.0}
  - {center: [1.149, 1.909], size: [0.082, 1.03], height: 0.5, yaw_deg: 0.0}
  - {center: [1.149, 3.714], size: [0.082, 0.904], height: 0.5, yaw_deg: 0.0}
  - {center: [1.149, 5.725], size: [0.082, 1.418], height: 0.5, yaw_deg: 0.0}
  - {center: [1.149, 8.06], size: [0.082, 1.64], height: 0.5, yaw_deg: 0.0}
  - {center: [2.337, 0.472], size: [0.082, 1.024], height: 0.5, yaw_deg: 0.0}
  - {center: [2.337, 2.346], size: [0.082, 1.056], height: 0.5, yaw_deg: 0.0}
  - {center: [2.337, 4.384], size: [0.082, 1.04], height: 0.5, yaw_deg: 0.0}
  - {center: [2.337, 6.611], size: [0.082, 1.454], height: 0.5, yaw_deg: 0.0}
  - {center: [2.337, 8.59], size: [0.082, 0.58], height: 0.5, yaw_deg: 0.0}
  - {center: [0.575, 1.716], size: [1.23, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [0.575, 3.9160000000000004], size: [1.23, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [0.575, 5.92], size: [1.23, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [2.95, 2.074], size: [1.308, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [2.95, 4.426], size: [1.308, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [2.95, 6.224], size: [1.308, 0.082], height: 0.5, yaw_deg: 0.0}
