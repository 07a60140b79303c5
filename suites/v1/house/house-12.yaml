# aif scene random --family house --seed 12 --min-gap 0.8 --min-separation 3
# floor covered 0.0657; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 10.22, height: 11.18, wall_thickness: 0.1, wall_height: 0.5}
home: [1.103, 5.644]
object: [9.595, 10.523]
obstacles:
  - {center: [3.679, 0.439], size: [0.114, 0.958], height: 0.5, yaw_deg: 0.0}
  - {center: [3.679, 3.835], size: [0.114, 3.894], height: 0.5, yaw_deg: 0.0}
  - {center: [3.679, 7.718], size: [0.114, 2.156], height: 0.5, yaw_deg: 0.0}
  - {center: [3.679, 10.391], size: [0.114, 1.658], height: 0.5, yaw_deg: 0.0}
  - {center: [6.583, 0.964], size: [0.114, 2.008], height: 0.5, yaw_deg: 0.0}
  - {center: [6.583, 4.144], size: [0.114, 2.776], height: 0.5, yaw_deg: 0.0}
  - {center: [6.583, 7.449], size: [0.114, 1.93], height: 0.5, yaw_deg: 0.0}
  - {center: [6.583, 10.252], size: [0.114, 1.936], height: 0.5, yaw_deg: 0.0}
  - {center: [0.16, 3.728], size: [0.4, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [2.651, 3.728], size: [2.918, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [7.662, 3.728], size: [5.196, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [1.003, 7.795], size: [2.086, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [4.044, 7.795], size: [2.364, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [8.228, 7.795], size: [4.064, 0.114], height: 0.5, yaw_deg: 0.0}
  - {center: [5.182, 0.571], size: [0.77, 1.142], height: 0.46, yaw_deg: 0.0}
  - {center: [5.456, 6.117], size: [0.468, 1.158], height: 0.77, yaw_deg: 178.8}
  - {center: [1.828, 9.291], size: [0.648, 0.894], height: 0.59, yaw_deg: 166.7}
  - {center: [1.832, 10.901], size: [1.16, 0.558], height: 0.85, yaw_deg: 0.0}
  - {center: [5.237, 9.331], size: [1.114, 0.422], height: 0.57, yaw_deg: 114.0}
  - {center: [7.77, 9.307], size: [1.02, 0.534], height: 0.46, yaw_deg: 91.4}
