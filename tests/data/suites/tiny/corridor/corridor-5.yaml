# aif scene random --family corridor --seed 5 --min-gap 0.8 --min-separation 3
# floor covered 0.0538; 1 draw(s)
# aif scene: room extent (m), home and object positions (m), furniture boxes
# (footprint centre and size in m, height in m, yaw about z in degrees).
room: {width: 3.67, height: 8.96, wall_thickness: 0.1, wall_height: 0.5}
home: [1.771, 8.246]
object: [1.765, 0.629]
obstacles:
  - {center: [1.153, 0.352], size: [0.098, 0.784], height: 0.5, yaw_deg: 0.0}
  - {center: [1.153, 2.119], size: [0.098, 1.038], height: 0.5, yaw_deg: 0.0}
  - {center: [1.153, 4.58], size: [0.098, 2.1], height: 0.5, yaw_deg: 0.0}
  - {center: [1.153, 7.091], size: [0.098, 1.114], height: 0.5, yaw_deg: 0.0}
  - {center: [1.153, 8.763], size: [0.098, 0.474], height: 0.5, yaw_deg: 0.0}
  - {center: [2.427, 0.367], size: [0.098, 0.814], height: 0.5, yaw_deg: 0.0}
  - {center: [2.427, 2.069], size: [0.098, 0.882], height: 0.5, yaw_deg: 0.0}
  - {center: [2.427, 4.263], size: [0.098, 1.818], height: 0.5, yaw_deg: 0.0}
  - {center: [2.427, 6.483], size: [0.098, 1.01], height: 0.5, yaw_deg: 0.0}
  - {center: [2.427, 8.408], size: [0.098, 1.184], height: 0.5, yaw_deg: 0.0}
  - {center: [0.581, 2.384], size: [1.242, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [0.581, 4.566], size: [1.242, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [0.581, 6.92], size: [1.242, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [3.044, 2.192], size: [1.332, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [3.044, 4.402], size: [1.332, 0.098], height: 0.5, yaw_deg: 0.0}
  - {center: [3.044, 6.57], size: [1.332, 0.098], height: 0.5, yaw_deg: 0.0}
