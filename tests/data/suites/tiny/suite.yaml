# A small suite for the tests (tests/suite_test.cpp): two families, five episodes.
suite: tiny
families:
  - {family: divider, scene_seeds: [3], episode_seeds: [1, 2, 3]}
  - {family: corridor, scene_seeds: [2, 5], episode_seeds: [7]}
