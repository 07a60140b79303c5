// The run's constant model (MuJoCo's mjModel idea): every number of the paper lives in the config
// table include/aif/config.def exactly once, as a default with its units, range and the paper
// section it comes from. Where the paper says "approximately" or gives no number, the value is
// ours and the doc says so ("ours"). This header declares the structs from that table;
// `aif config` prints them as YAML, and a config file or `--set key=value` overrides them. The
// key of each field in YAML is its path below, e.g. `plant.a_v`, `voices.goal.weight`.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aif {

// How the plant finds out whether a step is blocked by walls or furniture (sec 4.2).
enum class CollisionMode {
  kSweep,  // "sweep": a Bullet convex sweep of the robot's footprint (default)
  kRay,    // "ray": the paper's thin centre ray
};

// Which implementation answers the range rays, the grasp's line of sight and the centre-ray
// motion check against walls and furniture (src/world/world.cpp).
enum class RayBackend {
  kBullet,     // "bullet": Bullet's ray test on the boxes' triangles, in float, evaluated by a
               // flat loop bit-identical to Bullet's (src/world/flat_bullet_rays.hpp)
  kExact,      // "exact": ray against box in double, src/world/exact_rays.hpp
  kBulletApi,  // "bullet-api": the same test through btCollisionWorld::rayTestSingle (the
               // reference the flat loop is checked against)
};

// Which decision rule acts when no scripted routine does (sec 14, step 6).
enum class ControllerKind {
  kActiveInference,  // "aif": the paper's planner with its voices
  kReactive,         // "reactive": goal attraction + ray repulsion, no map, no model
  kRandom,           // "random": a random primitive, held for commitment.steps
  kFrontier,         // "frontier": the object search's frontier-exploration baseline, steered
                     // by the reactive rule (controllers/frontier.hpp)
  kCoverage,         // "coverage": the object search's boustrophedon-sweep baseline, steered
                     // by the reactive rule (controllers/coverage.hpp)
};

// How the goal voice measures the distance to the goal (sec 9.1, eqs 24-26).
enum class GoalDistance {
  kEuclidean,  // "euclidean": the straight line, the paper
  kField,      // "field": cost-to-go over the belief map (the navigator, distance_field.hpp)
};

// How the planner picks the candidate it proposes each planned step (sec 9; commitment, sec 10,
// then weighs the proposal against the primitive it is committed to).
enum class Selection {
  kArgmin,   // "argmin": the lowest total J, the paper
  kSoftmax,  // "softmax": a draw from the policy posterior q = softmax(-precision * J)
};

// The kind of procedural room `aif scene random` draws (src/world/families/, docs/scenes.md).
enum class RoomFamily {
  kFurnished,   // "furnished": furniture boxes in one room (the knobs random_scene.*)
  kDivider,     // "divider": a wall across the room with one door
  kZigzag,      // "zigzag": parallel walls whose doors alternate ends
  kUtrap,       // "utrap": a U of three walls opening toward home, the object behind it
  kCorridor,    // "corridor": a long corridor with side alcoves, home and object at its ends
  kNarrowDoor,  // "narrow-door": a divider whose door is 0.6-0.7 m wide
  kHouse,       // "house": a grid of rooms joined by doors, with loops
};

// The words of each choice in YAML, CSV, JSON and Python, in enumerator order. Strings exist
// only at those edges; inside the library the enums are used.
inline constexpr std::array<const char*, 2> kCollisionModeWords = {"sweep", "ray"};
inline constexpr std::array<const char*, 3> kRayBackendWords = {"bullet", "exact", "bullet-api"};
inline constexpr std::array<const char*, 5> kControllerKindWords = {"aif", "reactive", "random", "frontier", "coverage"};
inline constexpr std::array<const char*, 2> kGoalDistanceWords = {"euclidean", "field"};
inline constexpr std::array<const char*, 2> kSelectionWords = {"argmin", "softmax"};
constexpr const auto& choice_words(CollisionMode) { return kCollisionModeWords; }
constexpr const auto& choice_words(RayBackend) { return kRayBackendWords; }
constexpr const auto& choice_words(ControllerKind) { return kControllerKindWords; }
constexpr const auto& choice_words(GoalDistance) { return kGoalDistanceWords; }
constexpr const auto& choice_words(Selection) { return kSelectionWords; }
inline constexpr std::array<const char*, 7> kRoomFamilyWords = {
    "furnished", "divider", "zigzag", "utrap", "corridor", "narrow-door", "house"};
constexpr const auto& choice_words(RoomFamily) { return kRoomFamilyWords; }

// A choice's word ("?" for a value outside the enum).
template <class E>
constexpr const char* choice_word(E e) {
  const auto& words = choice_words(e);
  const auto i = static_cast<std::size_t>(e);
  return i < words.size() ? words[i] : "?";
}
inline const char* to_string(CollisionMode m) { return choice_word(m); }
inline const char* to_string(RayBackend b) { return choice_word(b); }
inline const char* to_string(ControllerKind k) { return choice_word(k); }
inline const char* to_string(GoalDistance d) { return choice_word(d); }
inline const char* to_string(Selection s) { return choice_word(s); }
inline const char* to_string(RoomFamily f) { return choice_word(f); }

// The choice spelled `word`, or nullopt: parse_choice<CollisionMode>("ray").
template <class E>
constexpr std::optional<E> parse_choice(std::string_view word) {
  const auto& words = choice_words(E{});
  for (std::size_t i = 0; i < words.size(); ++i)
    if (word == words[i]) return static_cast<E>(i);
  return std::nullopt;
}

// The paper's five voices in the order of the sum J (builtin_voices.def): planner.voices'
// default.
inline std::vector<std::string> paper_voices() {
  std::vector<std::string> out;
#define AIF_VOICE(Struct, name, paper) \
  if (paper) out.emplace_back(#name);
#include "aif/builtin_voices.def"
#undef AIF_VOICE
  return out;
}

// The config structs, one per AIF_SECTION of the table, each field with its default.
#define AIF_SECTION(Struct) struct Struct {
#define AIF_KEY(type, name, value, range, doc) type name = value;
#define AIF_BLOCK(Struct, name, key, value, doc_prefix) Struct name = value;
#define AIF_PRIMITIVE(name, v_cmd, omega_cmd, label) std::array<double, 2> name{v_cmd, omega_cmd};
#define AIF_END(Struct) };
#include "aif/config.def"
#undef AIF_SECTION
#undef AIF_KEY
#undef AIF_BLOCK
#undef AIF_PRIMITIVE
#undef AIF_END

// The nine motor primitives of sec 8 in the planner's order: name (the primitives.* key), the
// field holding its [v_cmd, omega_cmd] and the viewer's short label.
struct PrimitiveEntry {
  const char* name;
  std::array<double, 2> PrimitivesConfig::*command;
  const char* label;
};
#define AIF_SECTION(Struct)
#define AIF_KEY(type, name, value, range, doc)
#define AIF_BLOCK(Struct, name, key, value, doc_prefix)
#define AIF_PRIMITIVE(name, v_cmd, omega_cmd, label) PrimitiveEntry{#name, &PrimitivesConfig::name, label},
#define AIF_END(Struct)
inline constexpr PrimitiveEntry kPrimitiveTable[] = {
#include "aif/config.def"
};
#undef AIF_SECTION
#undef AIF_KEY
#undef AIF_BLOCK
#undef AIF_PRIMITIVE
#undef AIF_END

}  // namespace aif
