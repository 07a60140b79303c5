#include "aif/primitives.hpp"

namespace aif {

std::vector<Primitive> make_primitives(const PrimitivesConfig& c) {
  auto p = [](const char* name, const std::array<double, 2>& u) {
    return Primitive{name, Command{u[0], u[1]}};
  };
  return {p("forward", c.forward),         p("slow_forward", c.slow_forward),
          p("left_arc", c.left_arc),       p("right_arc", c.right_arc),
          p("gentle_left", c.gentle_left), p("gentle_right", c.gentle_right),
          p("pivot_left", c.pivot_left),   p("pivot_right", c.pivot_right),
          p("reverse", c.reverse)};
}

}  // namespace aif
