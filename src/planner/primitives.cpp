#include "aif/primitives.hpp"

namespace aif {

std::vector<Primitive> make_primitives(const PrimitivesConfig& c) {
  std::vector<Primitive> out;
  for (const PrimitiveEntry& p : kPrimitiveTable)
    out.push_back(Primitive{p.name, Command{(c.*p.command)[0], (c.*p.command)[1]}});
  return out;
}

}  // namespace aif
