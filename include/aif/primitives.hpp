// The policy library of sec 8: nine named motor primitives, each a constant command.
#pragma once

#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/plant.hpp"

namespace aif {

struct Primitive {
  std::string name;
  Command command;
};

// In the paper's order: forward, slow_forward, left_arc, right_arc, gentle_left, gentle_right,
// pivot_left, pivot_right, reverse.
std::vector<Primitive> make_primitives(const PrimitivesConfig& cfg);

}  // namespace aif
