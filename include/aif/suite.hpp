// Frozen evaluation suites (suites/<name>/ in the repository, `aif eval --suite NAME`): a
// manifest, suite.yaml, naming per room family the seeds of its scenes and the seeds of the
// episodes each scene runs, and the scene files themselves, <family>/<family>-<seed>.yaml (made
// by `aif scene random --family F --seed S`, see scripts/make-suite.sh). The files, not the
// generator, are the suite: a result quoted against v1 reproduces from them even after the
// generator changes (which makes a v2).
//
//   suite: v1
//   families:
//     - {family: divider, scene_seeds: [1, 2, 3], episode_seeds: [1, 2]}
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/scene.hpp"

namespace aif {

struct SuiteFamily {
  std::string name;                     // the family's word ("divider"), also its folder
  std::vector<uint64_t> scene_seeds;    // its scenes, <name>/<name>-<seed>.yaml
  std::vector<uint64_t> episode_seeds;  // each scene runs once per seed (`aif run --seed`)
};

struct SuiteScene {
  std::string family;  // the family it belongs to
  std::string file;    // its path in the suite folder ("divider/divider-3.yaml")
  uint64_t seed = 0;   // the room seed it was made from
  std::string digest;  // FNV-1a 64 of the file's bytes (hex)
  Scene scene;         // read from those bytes and validated
};

// One episode of the suite: a scene (index into Suite::scenes) and the episode's seed.
struct SuiteEpisode {
  int scene = 0;
  uint64_t seed = 0;
};

struct Suite {
  std::string name;             // the manifest's `suite`
  std::string folder;           // where it was found
  std::string manifest_digest;  // FNV-1a 64 of suite.yaml's bytes (hex)
  std::string scenes_digest;    // FNV-1a 64 of every scene's file name and digest, in order
  std::vector<SuiteFamily> families;
  std::vector<SuiteScene> scenes;      // by family in manifest order, then by scene seed
  std::vector<SuiteEpisode> episodes;  // by scene, then by the family's episode seeds
};

// The folder of suite `spec`: `spec` itself when it is a folder holding suite.yaml, else
// suites/<spec> under $AIF_SUITES (a folder of suites), the working directory, and the folder
// above the running executable's (so build/aif finds the repository's suites/ from anywhere).
// Throws InputError "--suite <spec>: no suite of that name (looked in ...)".
std::string find_suite(const std::string& spec);

// Reads the manifest and every scene file of suite `spec` (see find_suite), checking each
// scene against `config` (the robot). With `families` not empty, only those families, in the
// suite's order. Throws InputError naming the file and key, or the unknown family.
Suite load_suite(const std::string& spec, const Config& config, const std::vector<std::string>& families = {});

}  // namespace aif
