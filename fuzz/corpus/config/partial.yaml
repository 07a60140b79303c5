plant:
  a_v: 0.9
voices:
  goal: {weight: 1.5, enabled: false}
