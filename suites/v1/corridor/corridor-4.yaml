# aif scene random --family corridor --seed 4 --min-gap 0.8 --min-separation 3
# floor covered 0.0449; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.566, height: 8.08, wall_thickness: 0.1, wall_height: 0.5}
home: [1.817, 0.746]
object: [1.808, 7.226]
obstacles:
  - {center: [1.266, 0.252], size: [0.08, 0.584], height: 0.5, yaw_deg: 0.0}
  - {center: [1.266, 2.103], size: [0.08, 1.486], height: 0.5, yaw_deg: 0.0}
  - {center: [1.266, 4.006], size: [0.08, 0.668], height: 0.5, yaw_deg: 0.0}
  - {center: [1.266, 5.929], size: [0.08, 1.562], height: 0.5, yaw_deg: 0.0}
  - {center: [1.266, 7.852], size: [0.08, 0.536], height: 0.5, yaw_deg: 0.0}
  - {center: [2.36, 0.174], size: [0.08, 0.428], height: 0.5, yaw_deg: 0.0}
  - {center: [2.36, 1.957], size: [0.08, 1.19], height: 0.5, yaw_deg: 0.0}
  - {center: [2.36, 3.784], size: [0.08, 0.688], height: 0.5, yaw_deg: 0.0}
  - {center: [2.36, 5.737], size: [0.08, 1.238], height: 0.5, yaw_deg: 0.0}
  - {center: [2.36, 7.731], size: [0.08, 0.778], height: 0.5, yaw_deg: 0.0}
  - {center: [0.633, 2.004], size: [1.346, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [0.633, 3.934], size: [1.346, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [0.633, 5.9559999999999995], size: [1.346, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [2.963, 2.178], size: [1.286, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [2.963, 3.7880000000000003], size: [1.286, 0.08], height: 0.5, yaw_deg: 0.0}
  - {center: [2.963, 6.0280000000000005], size: [1.286, 0.08], height: 0.5, yaw_deg: 0.0}
