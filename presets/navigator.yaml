# preset navigator: the default agent, navigating on its own map (beyond the paper). Each entry
# under voices and map is an addition listed in src/io/additions.cpp; all are described in
# docs/presets.md.

voices:
  goal:
    distance: field          # cost-to-go over the belief map, heading along its descent
  safety:
    unseen_penalty: 1.0      # reversing into what the forward-looking rays never saw is a risk

map:
  cell_size: 0.08333333333333333  # the paper's 6/72 m cells in rooms of any size
  contact_evidence: true   # a bump puts the obstacle it met into the map
