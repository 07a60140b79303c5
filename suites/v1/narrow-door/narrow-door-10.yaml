# aif scene random --family narrow-door --seed 10 --room-width 6 --room-height 6 --min-gap 0.8 --min-separation 3
# floor covered 0.0333; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}
home: [1.475, 1.313]
object: [1.151, 4.846]
obstacles:
  - {center: [1.568, 2.725], size: [3.216, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [4.933, 2.725], size: [2.214, 0.096], height: 0.5, yaw_deg: 0.0}
  - {center: [3.537, 0.343], size: [0.528, 0.686], height: 0.59, yaw_deg: 0.0}
  - {center: [4.671, 5.626], size: [0.422, 0.748], height: 0.48, yaw_deg: 0.0}
