// Small YAML helpers shared by the config and scene readers (private to libaif).
// They read YAML 1.2 core-schema scalars strictly: a quoted scalar is a string, never a number,
// and only true/false are booleans, so "0.9" or yes in a config is reported, not guessed at.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace aif::io {

// Parses YAML text; malformed input throws InputError
// "<source>: malformed YAML at line L, column C: <yaml-cpp's reason>".
YAML::Node parse_yaml(const std::string& text, const std::string& source);

// A plain scalar in YAML number syntax (1, -2.5, 1e-3, .inf, .nan). Non-finite values are
// returned as such so the caller can say "finite"; anything else gives nullopt.
std::optional<double> read_number(const YAML::Node& node);
// A plain integer scalar (no fraction, no exponent) that fits a long long.
std::optional<long long> read_integer(const YAML::Node& node);
// A plain true/false (also True/TRUE/False/FALSE, as in the YAML 1.2 core schema).
std::optional<bool> read_bool(const YAML::Node& node);
// A two-element list of finite numbers.
std::optional<std::array<double, 2>> read_pair(const YAML::Node& node);

// What a node holds, for the "got ..." part of a message: numbers and booleans as written,
// other scalars in double quotes, short lists inline ([1, 0, 0]), "a map", "nothing".
std::string describe(const YAML::Node& node);

// Text of a double that reads back to the same bits (shortest round-trip form) and always
// looks like a float in YAML: 1/30 -> 0.03333333333333333, 1 -> 1.0.
std::string format_yaml_number(double x);
// A pair in YAML flow form: [1.0, -0.45].
std::string format_yaml_pair(const std::array<double, 2>& p);
// A string as a YAML scalar: plain when it is a simple word (sweep), else double-quoted.
std::string format_yaml_string(const std::string& s);
// The same shortest form without the forced ".0", for messages: 1 -> 1, 1.5 -> 1.5.
std::string format_short(double x);

}  // namespace aif::io
