primitives:
  forward: [0.8, 0.1]
map:
  logodds_free: -0.03
