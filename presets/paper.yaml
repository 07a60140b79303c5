# preset paper: the agent of the paper as written (A. D. Shaw, "A Hybrid Active Inference Agent
# in a 3D Physical World"), wherever the paper speaks. Every addition of ours beyond the paper is
# switched off here; where the paper gives no number, the value is our documented choice (the
# entries marked "ours" in `aif config`, listed in docs/presets.md).
#
#   aif run --preset paper            aif eval --preset paper ...
#   aif config --preset paper         prints the whole effective config

plant:
  collision: ray              # sec 4.2: a ray from the current to the proposed base position

voices:
  goal:
    distance: euclidean       # sec 9.1: startDist, endDist and the heading to the goal itself
  safety:
    blocked_penalty: 0.0      # sec 9.2 names two direct penalties only (touch, near ray)
    unseen_penalty: 0.0

map:
  cell_size: 0.0              # sec 6.2: 72 x 72 cells over the room
  contact_evidence: false     # sec 6.2: the map takes evidence from the rays only

escape:
  blocked_is_contact: false   # sec 11: touch events are the rays' touch flag only

# The simulated world as PyBullet gives it to the paper's code (not the agent: docs/presets.md,
# "The world"): Bullet's float ray test (rayTestBatch), the object created awake, and the rays'
# ends computed per ray.
world:
  rays: bullet                # Bullet's triangle ray test, bit for bit; the default is exact
  object_starts_asleep: false # Bullet creates bodies awake and settles them for 2 s
  fan_by_rotation: false      # each ray's end from cos and sin of heading plus its angle
