# aif scene random --family zigzag --seed 41 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0284; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [4.146, 1.293]
object: [5.286, 5.412]
obstacles:
  - {center: [3.422, 2.176], size: [5.236, 0.102], height: 0.5, yaw_deg: 0.0}
  - {center: [2.499, 3.931], size: [5.078, 0.102], height: 0.5, yaw_deg: 0.0}
