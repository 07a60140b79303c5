// The config table include/aif/config.def is the one source of the config: every field of every
// config struct has exactly one line there (so one key, with a default, a range and a doc), and
// the key registry made from it reaches each field exactly once. A field written into the table
// by hand (a plain `double x = 1;`) does not even compile: config.hpp reads the table once with
// every macro but AIF_PRIMITIVE empty. The field count below catches a struct that grows any
// other way, and the registry checks catch a key that reaches the wrong field.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "aif/config.hpp"
#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "io/config_table.hpp"

namespace aif {
namespace {

// Converts to any type, so T{AnyField{}, ...} compiles for at most as many initialisers as the
// aggregate T has fields (only used in unevaluated contexts, never defined).
struct AnyField {
  template <class T>
  operator T() const;
};

template <class T, std::size_t... I>
constexpr bool initialisable_from(std::index_sequence<I...>) {
  return requires { T{(static_cast<void>(I), AnyField{})...}; };
}

// The number of fields of the aggregate T.
template <class T, std::size_t N = 0>
constexpr std::size_t field_count() {
  if constexpr (initialisable_from<T>(std::make_index_sequence<N + 1>{})) {
    return field_count<T, N + 1>();
  } else {
    return N;
  }
}

// The counter counts fields of every type a config struct uses, nested structs as one.
struct Probe {
  double a = 0.0;
  int b = 0;
  bool c = false;
  std::array<double, 2> d{};
  std::vector<std::string> e;
  CollisionMode f = CollisionMode::kSweep;
  MotionParams g;
};
static_assert(field_count<Probe>() == 7);
static_assert(field_count<MotionParams>() == 5);

struct Section {
  const char* name;
  std::size_t fields;  // of the struct
  std::size_t lines;   // of the table
};

// clang-format off
#define AIF_SECTION(Struct) Section{#Struct, field_count<Struct>(), 0
#define AIF_KEY(...) + 1
#define AIF_BLOCK(...) + 1
#define AIF_PRIMITIVE(...) + 1
#define AIF_END(Struct) },
const Section kSections[] = {
#include "aif/config.def"
};
#undef AIF_SECTION
#undef AIF_KEY
#undef AIF_BLOCK
#undef AIF_PRIMITIVE
#undef AIF_END
// clang-format on

TEST(ConfigTable, EveryStructFieldHasOneLine) {
  ASSERT_GE(std::size(kSections), 20u);
  for (const Section& s : kSections) {
    EXPECT_EQ(s.fields, s.lines) << s.name << " has " << s.fields << " fields but " << s.lines
                                 << " lines in include/aif/config.def: give every field its "
                                    "AIF_KEY line (default, range, doc)";
  }
}

TEST(ConfigTable, EveryKeyReachesItsOwnField) {
  // Distinct, non-overlapping fields inside one Config, as many as there are keys.
  Config c;
  const char* base = reinterpret_cast<const char*>(&c);
  std::set<std::pair<std::ptrdiff_t, std::size_t>> spans;
  const std::vector<config_table::Entry> entries = config_table::collect_entries();
  for (const config_table::Entry& e : entries) {
    std::visit(
        [&](const auto& accessor) {
          const auto* field = accessor(c);
          const std::ptrdiff_t at = reinterpret_cast<const char*>(field) - base;
          EXPECT_GE(at, 0) << e.key;
          EXPECT_LE(at + static_cast<std::ptrdiff_t>(sizeof(*field)),
                    static_cast<std::ptrdiff_t>(sizeof(Config)))
              << e.key;
          spans.insert({at, sizeof(*field)});
        },
        e.field);
  }
  EXPECT_EQ(spans.size(), entries.size());
  std::ptrdiff_t end = 0;
  for (const auto& [at, size] : spans) {
    EXPECT_GE(at, end) << "two keys share a field";
    end = at + static_cast<std::ptrdiff_t>(size);
  }
  // Every key has a doc, and the registry is what config_keys() lists.
  std::vector<std::string> keys;
  for (const config_table::Entry& e : entries) {
    EXPECT_FALSE(e.doc.empty()) << e.key;
    keys.push_back(e.key);
  }
  EXPECT_EQ(keys, config_keys());
}

TEST(ConfigTable, PrimitivesComeFromTheTable) {
  // Nine primitives in the paper's order, each a primitives.* key with its own short label.
  ASSERT_EQ(std::size(kPrimitiveTable), 9u);
  EXPECT_STREQ(kPrimitiveTable[0].name, "forward");
  EXPECT_STREQ(kPrimitiveTable[8].name, "reverse");
  std::set<std::string> labels;
  const Config c;
  for (const PrimitiveEntry& p : kPrimitiveTable) {
    labels.insert(p.label);
    const ConfigValue v = config_value(c, std::string("primitives.") + p.name);
    EXPECT_EQ((std::get<std::array<double, 2>>(v)), c.primitives.*p.command) << p.name;
  }
  EXPECT_EQ(labels.size(), 9u);
  EXPECT_EQ(c.primitives.pivot_left, (std::array<double, 2>{0.0, 0.95}));
}

TEST(ConfigTable, ChoicesHaveOneWordEach) {
  EXPECT_STREQ(to_string(CollisionMode::kSweep), "sweep");
  EXPECT_STREQ(to_string(CollisionMode::kRay), "ray");
  EXPECT_STREQ(to_string(ControllerKind::kActiveInference), "aif");
  EXPECT_STREQ(to_string(ControllerKind::kReactive), "reactive");
  EXPECT_STREQ(to_string(ControllerKind::kRandom), "random");
  EXPECT_EQ(parse_choice<ControllerKind>("random"), ControllerKind::kRandom);
  EXPECT_EQ(parse_choice<CollisionMode>("ray"), CollisionMode::kRay);
  EXPECT_EQ(parse_choice<CollisionMode>("laser"), std::nullopt);
  EXPECT_STREQ(to_string(RayBackend::kBullet), "bullet");
  EXPECT_EQ(parse_choice<RayBackend>("exact"), RayBackend::kExact);
  EXPECT_EQ(parse_choice<ControllerKind>("Random"), std::nullopt);
  EXPECT_STREQ(to_string(static_cast<CollisionMode>(9)), "?");
}

TEST(ConfigTable, TypedValues) {
  Config c;
  c.controller.kind = ControllerKind::kReactive;
  EXPECT_EQ(std::get<double>(config_value(c, "voices.goal.weight")), 2.2);
  EXPECT_EQ(std::get<int>(config_value(c, "map.cells")), 72);
  EXPECT_EQ(std::get<bool>(config_value(c, "model.adapt")), true);
  EXPECT_EQ(std::get<std::string>(config_value(c, "plant.collision")), "sweep");
  EXPECT_EQ(std::get<std::string>(config_value(c, "controller.kind")), "reactive");
  EXPECT_EQ(std::get<std::vector<std::string>>(config_value(c, "planner.voices")),
            (std::vector<std::string>{"goal", "safety", "epistemic", "efficiency", "memory"}));
  EXPECT_EQ(config_value_yaml(c, "random_scene.clutter"), "0.12");
  EXPECT_THROW(config_value(c, "plant.params.a_v"), InputError);
  EXPECT_THROW(config_value(c, "plant"), InputError);
}

}  // namespace
}  // namespace aif
