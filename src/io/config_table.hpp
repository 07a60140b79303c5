// The config table (include/aif/config.def) as a registry of keys, private to libaif: for each
// key its dotted name, a typed accessor to its field in a Config, its allowed range and its doc.
// config_io.cpp reads, overrides, validates and prints the Config through it.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "aif/config.hpp"

namespace aif::config_table {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Allowed interval of a number (an int key uses it with integer bounds; a pair key applies it to
// both elements; a list key bounds its length with it).
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;  // true: lo itself is excluded
};
constexpr Range in(double lo, double hi) { return {lo, hi, false}; }    // [lo, hi]
constexpr Range above(double lo, double hi) { return {lo, hi, true}; }  // (lo, hi]

// Ranges shared by many keys.
constexpr Range kFraction = in(0.0, 1.0);    // probabilities, low-pass weights
constexpr Range kWeight = in(0.0, 100.0);    // voice weights, gains, penalties
constexpr Range kSteps = in(0.0, 10000.0);   // step counts where zero is a valid "skip"
constexpr Range kPhase = in(1.0, 10000.0);   // step counts of phases that must last a step
constexpr Range kCommand = in(-10.0, 10.0);  // commands (unitless, clipped by the plant anyway)
constexpr Range kRetention = in(0.0, 1.5);   // a_v, a_w: above 1 is unstable but still testable
constexpr Range kGain = in(0.0, 10.0);       // b_v, b_w
constexpr Range kDrag = in(0.0, 5.0);        // d_turn
constexpr Range kAny{};                      // bool and choice keys

using Names = std::vector<std::string>;

// A typed pointer to one field of a Config; the alternative selects the key's type. A key of a
// new type (a new enum, say) needs an alternative here and a case in config_io.cpp.
template <class T>
using Accessor = std::function<T*(Config&)>;
using Field = std::variant<Accessor<double>, Accessor<int>, Accessor<bool>,
                           Accessor<std::array<double, 2>>, Accessor<Names>,
                           Accessor<std::optional<double>>, Accessor<CollisionMode>,
                           Accessor<RayBackend>, Accessor<ControllerKind>, Accessor<GoalDistance>,
                           Accessor<RoomFamily>, Accessor<Selection>>;

struct Entry {
  std::string key;  // dotted YAML path, e.g. "plant.a_v"
  Field field;
  Range range;
  std::string doc;  // units and paper section, printed as the YAML comment
};

// One function per AIF_SECTION of the table, calling for each line
//   v.key(name, &Struct::field, range, doc)             for AIF_KEY and AIF_PRIMITIVE,
//   v.block(key, &Struct::field, doc_prefix)             for AIF_BLOCK,
// in table order.
// clang-format off
#define AIF_SECTION(Struct) template <class V> void visit_section(V& v, const Struct*) { using Self = Struct;
#define AIF_KEY(type, name, value, range, doc) v.key(#name, &Self::name, range, doc);
#define AIF_BLOCK(Struct, name, key, value, doc_prefix) v.block(key, &Self::name, doc_prefix);
#define AIF_PRIMITIVE(name, v_cmd, omega_cmd, label) \
  v.key(#name, &Self::name, kCommand, "motor primitive [v_cmd, omega_cmd] (-), sec 8");
#define AIF_END(Struct) }
#include "aif/config.def"
#undef AIF_SECTION
#undef AIF_KEY
#undef AIF_BLOCK
#undef AIF_PRIMITIVE
#undef AIF_END
// clang-format on

// Collects the entries of the struct `Outer` (reached from a Config through `outer`) and of the
// blocks nested in it.
template <class Outer>
struct EntryCollector {
  std::string prefix;      // "plant." for PlantConfig; "" for Config
  std::string doc_prefix;  // "true plant: " for plant.params
  Accessor<Outer> outer;
  std::vector<Entry>& out;

  template <class T>
  void key(std::string_view name, T Outer::*member, const Range& range, std::string_view doc) {
    Accessor<T> field = [o = outer, member](Config& c) { return &(o(c)->*member); };
    out.push_back({prefix + std::string(name), Field(std::move(field)), range,
                   doc_prefix + std::string(doc)});
  }

  template <class Block>
  void block(std::string_view key, Block Outer::*member, std::string_view block_doc_prefix) {
    EntryCollector<Block> inner{key.empty() ? prefix : prefix + std::string(key) + ".",
                                doc_prefix + std::string(block_doc_prefix),
                                [o = outer, member](Config& c) { return &(o(c)->*member); }, out};
    visit_section(inner, static_cast<const Block*>(nullptr));
  }
};

// Every key of the table, in print order.
inline std::vector<Entry> collect_entries() {
  std::vector<Entry> out;
  EntryCollector<Config> root{"", "", [](Config& c) { return &c; }, out};
  visit_section(root, static_cast<const Config*>(nullptr));
  return out;
}

}  // namespace aif::config_table
