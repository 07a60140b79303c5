// Reading YAML files and --set overrides, validation and printing of the Config, all through the
// key registry that src/io/config_table.hpp makes from the config table include/aif/config.def
// (each key's default, range and doc are written there once).
#include "aif/config_io.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string_view>
#include <type_traits>
#include <variant>

#include "aif/belief.hpp"
#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/nearest_name.hpp"
#include "aif/voice_registry.hpp"
#include "io/config_table.hpp"
#include "io/yaml_read.hpp"

namespace aif {

namespace {

using config_table::Entry;
using config_table::kInf;
using config_table::Names;
using config_table::Range;

// The field type an entry's accessor points to.
template <class Accessor>
using FieldType = std::remove_pointer_t<std::invoke_result_t<Accessor, Config&>>;

template <class T>
constexpr bool kIsChoice = std::is_enum_v<T>;

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = config_table::collect_entries();
  return entries;
}

const Entry* find_entry(std::string_view key) {
  for (const Entry& e : registry()) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

// A section is a proper prefix of some key: "plant", "voices", "voices.goal", "model.min".
bool is_section(std::string_view path) {
  for (const Entry& e : registry()) {
    if (e.key.size() > path.size() && std::string_view(e.key).substr(0, path.size()) == path &&
        e.key[path.size()] == '.') {
      return true;
    }
  }
  return false;
}

// The entry's field in a const Config. The accessors only form a pointer, and every caller of
// this function only reads through it, so dropping const here is safe.
template <class T>
const T* read_field(const Entry& e, const Config& config) {
  return std::get<config_table::Accessor<T>>(e.field)(const_cast<Config&>(config));
}

// ---- ranges and messages ----

bool in_range(double x, const Range& r) { return (r.lo_open ? x > r.lo : x >= r.lo) && x <= r.hi; }

// A bound as people write it: a whole number in digits ("10000000", not "1e+07").
std::string bound_text(double x) {
  if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  return io::format_short(x);
}

// "in [lo, hi]", "in (lo, hi]", or without an upper bound ">= lo", "> lo".
std::string range_text(const Range& r) {
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  std::string out = r.lo_open ? (r.hi == kInf ? "> " : "in (") : (r.hi == kInf ? ">= " : "in [");
  out += bound_text(r.lo);
  if (r.hi == kInf) return out;
  out += ", ";
  out += bound_text(r.hi);
  return out += "]";
}

template <class E>
std::string choices_text(E e) {
  std::string out;
  for (const char* word : choice_words(e)) (out += out.empty() ? "" : "|") += word;
  return out;
}

// What an entry accepts, for "expected ..." (`finite` adds the word when a non-finite was given).
std::string expected_text(const Entry& e, bool finite = false) {
  const std::string number = finite ? "a finite number" : "a number";
  return std::visit(
      [&](const auto& accessor) -> std::string {
        using T = FieldType<decltype(accessor)>;
        if constexpr (std::is_same_v<T, double>) return number + " " + range_text(e.range);
        if constexpr (std::is_same_v<T, std::optional<double>>) return "null or " + number + " " + range_text(e.range);
        if constexpr (std::is_same_v<T, int>) return "an integer " + range_text(e.range);
        if constexpr (std::is_same_v<T, bool>) return "true or false";
        if constexpr (std::is_same_v<T, std::array<double, 2>>) {
          return "a list [v_cmd, omega_cmd] of two numbers " + range_text(e.range);
        }
        if constexpr (std::is_same_v<T, Names>) {
          return "a list of " + bound_text(e.range.lo) + " to " + bound_text(e.range.hi) + " names";
        }
        if constexpr (kIsChoice<T>) return "one of " + choices_text(T{});
      },
      e.field);
}

// `lead` is the text before the key: "<file>: " for a file, "--set " for an override, so
// messages read "config.yaml: plant.a_v: ..." and "--set plant.a_v: ...".
// "unknown key (...)", with the nearest key when `key` looks like a typo of one
// (voices.goal.wieght: "; did you mean voices.goal.weight?").
std::string unknown_key(std::string_view key) {
  static const std::vector<std::string> keys = config_keys();
  return "unknown key (`aif config` lists them all)" + did_you_mean(key, keys);
}

[[noreturn]] void fail(const std::string& lead, std::string_view key, const std::string& what) {
  throw InputError(lead + std::string(key) + ": " + what);
}

// A name in a list: a plain word (letters, digits, '_'), as `aif config` prints it unquoted.
bool is_name(const YAML::Node& node) {
  if (!node.IsScalar() || node.Tag() != "?") return false;
  const std::string& s = node.Scalar();
  return !s.empty() && io::format_yaml_string(s) == s;
}

// ---- assignment from YAML ----

// Reads `node` into the entry's field of `config`, or throws naming the key after `lead`; the
// message ends "got <typed>" when the value was typed on the command line, else "got <node>".
void assign(const Entry& e, const YAML::Node& node, Config& config, const std::string& lead,
            const std::string& typed = "") {
  const auto reject = [&](bool finite = false) {
    fail(lead, e.key,
         "expected " + expected_text(e, finite) + ", got " + (typed.empty() ? io::describe(node) : typed));
  };
  std::visit(
      [&](const auto& accessor) {
        auto* field = accessor(config);
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>) {
          if constexpr (std::is_same_v<T, std::optional<double>>) {
            if (node.IsNull()) {  // `null`, `~` or nothing: not set
              *field = std::nullopt;
              return;
            }
          }
          const auto x = io::read_number(node);
          if (!x) reject();
          if (!std::isfinite(*x)) reject(true);
          if (!in_range(*x, e.range)) reject();
          *field = *x;
        } else if constexpr (std::is_same_v<T, int>) {
          const auto x = io::read_integer(node);
          if (!x || !in_range(static_cast<double>(*x), e.range)) reject();
          *field = static_cast<int>(*x);
        } else if constexpr (std::is_same_v<T, bool>) {
          const auto x = io::read_bool(node);
          if (!x) reject();
          *field = *x;
        } else if constexpr (std::is_same_v<T, std::array<double, 2>>) {
          const auto x = io::read_pair(node);
          if (!x || !in_range((*x)[0], e.range) || !in_range((*x)[1], e.range)) reject();
          *field = *x;
        } else if constexpr (std::is_same_v<T, Names>) {
          if (!node.IsSequence() || !in_range(static_cast<double>(node.size()), e.range)) reject();
          Names names;
          for (const auto& item : node) {
            if (!is_name(item)) reject();
            names.push_back(item.Scalar());
          }
          *field = std::move(names);
        } else {
          static_assert(kIsChoice<T>);
          // Choices are plain words, so a quoted "ray" is accepted as well.
          const auto x = node.IsScalar() ? parse_choice<T>(node.Scalar()) : std::nullopt;
          if (!x) reject();
          *field = *x;
        }
      },
      e.field);
}

// Walks one YAML map whose keys extend `prefix`, assigning entries and descending into sections.
void read_map(const YAML::Node& map, const std::string& prefix, Config& config,
              const std::string& lead, std::set<std::string>& seen) {
  for (const auto& item : map) {
    if (!item.first.IsScalar())
      fail(lead, prefix.empty() ? "(top level)" : prefix,
           "expected plain key names, got " + io::describe(item.first));
    const std::string path =
        prefix.empty() ? item.first.Scalar() : prefix + "." + item.first.Scalar();
    // yaml-cpp keeps duplicate keys; the second one would silently win, so refuse it.
    if (!seen.insert(path).second) fail(lead, path, "given twice");
    if (const Entry* e = find_entry(path)) {
      assign(*e, item.second, config, lead);
    } else if (is_section(path)) {
      if (item.second.IsNull()) continue;  // "plant:" with nothing under it
      if (!item.second.IsMap()) {
        fail(lead, path,
             "expected a map of " + path + ".* entries, got " + io::describe(item.second));
      }
      read_map(item.second, path, config, lead, seen);
    } else {
      fail(lead, path, unknown_key(path));
    }
  }
}

// ---- printing ----

std::string yaml_value(const Entry& e, const Config& config) {
  return std::visit(
      [&](const auto& accessor) -> std::string {
        using T = FieldType<decltype(accessor)>;
        const T& v = *read_field<T>(e, config);
        if constexpr (std::is_same_v<T, double>) return io::format_yaml_number(v);
        if constexpr (std::is_same_v<T, std::optional<double>>) return v ? io::format_yaml_number(*v) : "null";
        if constexpr (std::is_same_v<T, int>) return std::to_string(v);
        if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
        if constexpr (std::is_same_v<T, std::array<double, 2>>) return io::format_yaml_pair(v);
        if constexpr (std::is_same_v<T, Names>) {
          std::string out = "[";
          for (std::size_t i = 0; i < v.size(); ++i)
            (out += i ? ", " : "") += io::format_yaml_string(v[i]);
          return out + "]";
        }
        if constexpr (kIsChoice<T>) {
          // A value outside the enum (only a cast can make one) prints as its number, which
          // validate_config then refuses.
          const char* word = choice_word(v);
          return std::string_view(word) == "?" ? std::to_string(static_cast<int>(v)) : word;
        }
      },
      e.field);
}

// The entry's value as the library types it (choices as their words).
ConfigValue typed_value(const Entry& e, const Config& config) {
  return std::visit(
      [&](const auto& accessor) -> ConfigValue {
        using T = FieldType<decltype(accessor)>;
        const T& v = *read_field<T>(e, config);
        if constexpr (kIsChoice<T>) {
          return std::string(choice_word(v));
        } else {
          return v;
        }
      },
      e.field);
}

// The checks a file goes through, for the value an entry holds in `config`: the value is printed
// and read back into a scratch Config (printing is exact), so the messages match a file's.
void check_entry(const Entry& e, const Config& config, const std::string& lead) {
  Config scratch;
  assign(e, io::parse_yaml(yaml_value(e, config), lead + e.key), scratch, lead);
}

std::vector<std::string_view> split_key(std::string_view key) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return std::string(s.substr(first, s.find_last_not_of(" \t") - first + 1));
}

void set_entry(const std::string& key, const std::string& yaml_text, const std::string& lead,
               Config& config) {
  const Entry* e = find_entry(key);
  if (e == nullptr) fail(lead, key, unknown_key(key));
  const YAML::Node node = io::parse_yaml(yaml_text, lead + key);
  assign(*e, node, config, lead, trim(yaml_text));
}

// Who answers for a check between entries in validate_config: the last --set of a key, with
// its value as typed ("--set sensing.touch_range: ..., got 9.0"), else the source ("config.yaml:
// sensing.touch_range: ..., got 9"), with the value as printed.
class Blame {
 public:
  Blame(const std::string& source, const std::vector<std::string>& overrides) : source_(source) {
    for (const std::string& a : overrides) {
      const auto eq = a.find('=');
      if (eq != std::string::npos) typed_[trim(std::string_view(a).substr(0, eq))] = trim(std::string_view(a).substr(eq + 1));
    }
  }
  bool set(std::string_view key) const { return typed_.count(std::string(key)) > 0; }
  // The value of `key` as typed with --set, else as printed.
  std::string value(std::string_view key, const std::string& printed) const {
    const auto it = typed_.find(std::string(key));
    return it == typed_.end() || it->second.empty() ? printed : it->second;
  }
  std::string lead(std::string_view key) const { return set(key) ? "--set " : source_ + ": "; }
  [[noreturn]] void fail(std::string_view key, const std::string& what) const { aif::fail(lead(key), key, what); }
  // a `a_rel` b must hold (say "less than"; b `b_rel` a is the same from b's side): the key a
  // --set gave is blamed, a when both or neither.
  void order(bool ok, std::string_view a, const std::string& a_value, const char* a_rel, std::string_view b,
             const std::string& b_value, const char* b_rel) const {
    if (ok) return;
    if (!set(a) && set(b))
      fail(b, std::string("expected ") + b_rel + " " + std::string(a) + " (" + value(a, a_value) + "), got " +
                  value(b, b_value));
    fail(a, std::string("expected ") + a_rel + " " + std::string(b) + " (" + value(b, b_value) + "), got " +
                value(a, a_value));
  }

 private:
  std::string source_;
  std::map<std::string, std::string> typed_;
};

}  // namespace

void load_config_file(const std::string& path, Config& config) {
  parse_config_yaml(read_file(path), path, config);
}

void parse_config_yaml(const std::string& text, const std::string& source, Config& config) {
  const YAML::Node root = io::parse_yaml(text, source);
  if (root.IsNull()) return;  // empty or comment-only file: nothing to override
  if (!root.IsMap())
    throw InputError(source + ": expected a map of config sections, got " + io::describe(root));
  // Assign into a copy so a bad file leaves `config` untouched.
  Config updated = config;
  std::set<std::string> seen;
  read_map(root, "", updated, source + ": ", seen);
  config = updated;
}

void apply_config_override(const std::string& assignment, Config& config) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw InputError("--set " + assignment + ": expected key=value");
  const std::string key = trim(std::string_view(assignment).substr(0, eq));
  set_entry(key, assignment.substr(eq + 1), "--set ", config);
}

void set_config_entry(const std::string& key, const std::string& yaml_value,
                      const std::string& source, Config& config) {
  set_entry(key, yaml_value, source + ": ", config);
}

void validate_config(const Config& config, const std::string& source) {
  validate_config(config, source, {});
}

void validate_config(const Config& config, const std::string& source, const std::vector<std::string>& overrides) {
  const std::string lead = source + ": ";
  // Every entry's own range again, for a Config built in code.
  for (const Entry& e : registry()) check_entry(e, config, lead);

  const Blame blame(source, overrides);
  // Every listed voice exists, once (the planner refuses the list otherwise, too).
  if (const std::string why = builtin_voices().problem(config.planner.voices); !why.empty())
    blame.fail("planner.voices", why);

  using io::format_short;
  // Checks between entries.
  blame.order(config.map.logodds_min < config.map.logodds_max, "map.logodds_min", format_short(config.map.logodds_min),
              "less than", "map.logodds_max", format_short(config.map.logodds_max), "more than");
  // The occupancy map sums log-odds exactly on a lattice of step 1/D (D <= 10000).
  try {
    (void)make_lattice(config.map);
  } catch (const InputError& e) {
    // "map.logodds_hit: expected a multiple of 0.0001, got 0.00015": the --set that gave it.
    const std::string what = e.what();
    for (const char* key : {"map.logodds_free", "map.logodds_hit", "map.logodds_min", "map.logodds_max"})
      if (what.rfind(std::string(key) + ":", 0) == 0 && blame.set(key))
        blame.fail(key, "expected a multiple of 0.0001, got " + blame.value(key, ""));
    throw InputError(lead + what);
  }
  // A draw from the policy posterior needs its precision (null is "none").
  if (config.planner.selection == Selection::kSoftmax && !config.planner.precision)
    blame.fail(blame.set("planner.precision") ? "planner.precision" : "planner.selection",
               "softmax selection needs planner.precision (beta > 0, in 1/J units), got none");
  blame.order(config.sensing.touch_range < config.sensing.range, "sensing.touch_range",
              format_short(config.sensing.touch_range), "less than", "sensing.range",
              format_short(config.sensing.range), "more than");
  // The open fingers must fit around the cube, or no grasp can ever close on it.
  blame.order(config.grasp.finger_open_gap > config.object.size, "grasp.finger_open_gap",
              format_short(config.grasp.finger_open_gap), "more than", "object.size",
              format_short(config.object.size), "less than");
  blame.order(config.grasp.reach_max_steps >= config.grasp.reach_steps, "grasp.reach_max_steps",
              std::to_string(config.grasp.reach_max_steps), "at least", "grasp.reach_steps",
              std::to_string(config.grasp.reach_steps), "at most");
  // The learned model starts inside its own bounds, which are a non-empty interval.
  const char* names[] = {"a_v", "b_v", "a_w", "b_w", "d_turn"};
  const auto values = [](const MotionParams& p) {
    return std::array<double, 5>{p.a_v, p.b_v, p.a_w, p.b_w, p.d_turn};
  };
  const auto lo = values(config.model.min);
  const auto init = values(config.model.initial);
  const auto hi = values(config.model.max);
  for (std::size_t i = 0; i < 5; ++i) {
    const std::string n = names[i], min = "model.min." + n, max = "model.max." + n, initial = "model.initial." + n;
    blame.order(lo[i] <= hi[i], min, format_short(lo[i]), "at most", max, format_short(hi[i]), "at least");
    // A bound given with --set that shuts out the initial value (which was not) is to blame.
    if (!blame.set(initial)) {
      blame.order(!blame.set(min) || lo[i] <= init[i], min, format_short(lo[i]), "at most", initial,
                  format_short(init[i]), "at least");
      blame.order(!blame.set(max) || init[i] <= hi[i], max, format_short(hi[i]), "at least", initial,
                  format_short(init[i]), "at most");
    }
    if (!(lo[i] <= init[i] && init[i] <= hi[i])) {
      blame.fail(initial, "expected a value in [" + min + ", " + max + "] = [" + blame.value(min, format_short(lo[i])) +
                              ", " + blame.value(max, format_short(hi[i])) + "], got " +
                              blame.value(initial, format_short(init[i])));
    }
  }
}

void validate_config_section(const Config& config, std::string_view section,
                             const std::string& source) {
  const std::string lead = source + ": ";
  for (const Entry& e : registry()) {
    if (e.key.size() > section.size() && e.key.compare(0, section.size(), section) == 0 &&
        e.key[section.size()] == '.')
      check_entry(e, config, lead);
  }
}

std::string config_to_yaml(const Config& config) {
  // Lay out every line first, then align the comments in one column. A list of names (a flow
  // list as long as its user makes it) does not widen the column: its comment follows it.
  struct Line {
    std::string text;
    std::string_view comment;
    bool sets_column = false;
  };
  std::vector<Line> lines;
  std::vector<std::string_view> previous;
  for (const Entry& e : registry()) {
    const auto parts = split_key(e.key);
    // Open every section that differs from the previous key's path.
    std::size_t common = 0;
    while (common + 1 < parts.size() && common + 1 < previous.size() &&
           parts[common] == previous[common])
      ++common;
    for (std::size_t depth = common; depth + 1 < parts.size(); ++depth) {
      if (depth == 0 && !lines.empty())
        lines.push_back({"", {}});  // blank line between top-level sections
      lines.push_back({std::string(2 * depth, ' ') + std::string(parts[depth]) + ":", {}});
    }
    lines.push_back({std::string(2 * (parts.size() - 1), ' ') + std::string(parts.back()) + ": " +
                         yaml_value(e, config),
                     e.doc, !std::holds_alternative<config_table::Accessor<Names>>(e.field)});
    previous = parts;
  }
  std::size_t column = 0;
  for (const Line& l : lines) {
    if (l.sets_column) column = std::max(column, l.text.size());
  }
  std::string out =
      "# aif effective configuration: every entry, with units and paper section.\n"
      "# Load with --config FILE; override one entry with --set key=value.\n\n";
  for (const Line& l : lines) {
    out += l.text;
    if (!l.comment.empty())
      out += std::string(std::max(column, l.text.size()) - l.text.size() + 2, ' ') + "# " +
             std::string(l.comment);
    out += '\n';
  }
  return out;
}

void check_voice_weight(const std::string& voice, double weight, const std::string& source) {
  const std::string key = "voices." + voice + ".weight";
  const std::string lead = source.empty() ? "" : source + ": ";
  // A voice added from Python has no key of its own, and its scores the scale its author
  // chose: any finite weight >= 0 (a NaN or a negative weight would silently turn the planner
  // against the voice or decide nothing).
  const Entry python{key, config_table::Accessor<double>([](Config& c) { return &c.voices.goal.weight; }),
                     config_table::Range{0.0, config_table::kInf, false}, ""};
  const Entry* builtin = find_entry(key);
  Config scratch;
  assign(builtin ? *builtin : python, io::parse_yaml(io::format_yaml_number(weight), lead + key),
         scratch, lead);
}

std::vector<std::string> config_keys() {
  std::vector<std::string> keys;
  for (const Entry& e : registry()) keys.push_back(e.key);
  return keys;
}

ConfigValue config_value(const Config& config, std::string_view key) {
  const Entry* e = find_entry(key);
  if (e == nullptr) fail("", key, unknown_key(key));
  return typed_value(*e, config);
}

std::string config_value_yaml(const Config& config, std::string_view key) {
  const Entry* e = find_entry(key);
  if (e == nullptr) fail("", key, unknown_key(key));
  return yaml_value(*e, config);
}

}  // namespace aif
