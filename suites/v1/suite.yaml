# aif evaluation suite v1, written by scripts/make-suite.sh: do not edit (a change makes a
# new version). Each scene <family>/<family>-<seed>.yaml is `aif scene random --family <family>
# --seed <seed>` with the default knobs and robot; each runs once per episode seed
# (`aif run --scene <file> --seed <episode seed>`). Run them all with `aif eval --suite v1`.
suite: v1
families:
  - {family: furnished, scene_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20], episode_seeds: [1, 2]}
  - {family: divider, scene_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20], episode_seeds: [1, 2]}
  - {family: zigzag, scene_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20], episode_seeds: [1, 2]}
  - {family: utrap, scene_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20], episode_seeds: [1, 2]}
  - {family: corridor, scene_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20], episode_seeds: [1, 2]}
  - {family: narrow-door, scene_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20], episode_seeds: [1, 2]}
  - {family: house, scene_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20], episode_seeds: [1, 2]}
