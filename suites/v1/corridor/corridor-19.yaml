# aif scene random --family corridor --seed 19 --min-gap 0.8 --min-separation 3
# floor covered 0.0448; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 9.92, height: 3.788, wall_thickness: 0.1, wall_height: 0.5}
home: [0.845, 1.849]
object: [9.17, 1.896]
obstacles:
  - {center: [0.229, 1.303], size: [0.538, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [2.081, 1.303], size: [1.398, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [4.187, 1.303], size: [1.058, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [6.919, 1.303], size: [2.67, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [9.513, 1.303], size: [0.894, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [0.213, 2.457], size: [0.506, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [1.831, 2.457], size: [0.87, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [3.774, 2.457], size: [1.384, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [5.611, 2.457], size: [0.662, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [7.596, 2.457], size: [1.524, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [9.589, 2.457], size: [0.742, 0.082], height: 0.5, yaw_deg: 0.0}
  - {center: [2.298, 0.652], size: [0.082, 1.384], height: 0.5, yaw_deg: 0.0}
  - {center: [4.454000000000001, 0.652], size: [0.082, 1.384], height: 0.5, yaw_deg: 0.0}
  - {center: [6.808000000000001, 0.652], size: [0.082, 1.384], height: 0.5, yaw_deg: 0.0}
  - {center: [1.954, 3.122], size: [0.082, 1.412], height: 0.5, yaw_deg: 0.0}
  - {center: [3.706, 3.122], size: [0.082, 1.412], height: 0.5, yaw_deg: 0.0}
  - {center: [5.614, 3.122], size: [0.082, 1.412], height: 0.5, yaw_deg: 0.0}
  - {center: [7.402, 3.122], size: [0.082, 1.412], height: 0.5, yaw_deg: 0.0}
