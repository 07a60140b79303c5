# preset default: aif's own agent, the built-in defaults (this file changes nothing). It is the
# paper's agent (preset paper) with these additions, each a config key:
#
#   plant.collision: sweep              Bullet convex sweep of the robot's footprint, where the
#                                       paper traces a thin ray between the centres (sec 4.2):
#                                       the footprint, not the centre, must stay clear.
#   voices.safety.blocked_penalty: 3.0  a step the plant refused is a tactile cue: candidates
#                                       driving the same way again are penalised (sec 9.2 has
#                                       two direct penalties only).
#   escape.blocked_is_contact: true     a blocked step counts as contact for the escape trigger
#                                       (sec 11 counts touch events of the rays only), so traps
#                                       behind the robot, outside the ray fan, are noticed.
#
# Its simulated world differs from the paper's (PyBullet's) in three settings that are not the
# agent's (docs/presets.md, "The world"); preset paper sets them back:
#
#   world.rays: exact                   the range rays meet the boxes in double precision: the
#                                       ranges agree with Bullet's float ray test to its float
#                                       precision, at a third of its cost.
#   world.object_starts_asleep: true    the object at rest is placed asleep, as Bullet leaves it
#                                       after 2 s of settling: no dynamics step until touched.
#   world.fan_by_rotation: true         each range ray's direction is its fan direction turned
#                                       by the heading (one sincos a scan), the direction the
#                                       map walks; the paper's code takes cos and sin of heading
#                                       plus angle per ray: the two differ by a rounding.
