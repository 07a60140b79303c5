// Bad input (config, scene, command line) is reported as one InputError whose message is the
// single line the CLI prints before exiting with status 2: "<where>: <key>: <what was expected>".
#pragma once

#include <stdexcept>
#include <string>

namespace aif {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace aif
