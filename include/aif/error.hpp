// Bad input (config, scene, command line) is reported as one InputError whose message is the
// single line the CLI prints before exiting with status 2: "<where>: <key>: <what was expected>".
// A failure of the system while writing (a full disk, an I/O error) is an IoError: one line too,
// but exit status 1, since nothing the user typed was wrong. Both print their message through
// printable() (printable.hpp): what the user typed is echoed on one line, with its control
// characters escaped, and cut with " … " when long.
#pragma once

#include <stdexcept>
#include <string>

#include "aif/printable.hpp"

namespace aif {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(printable(message)) {}
};

class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& message) : std::runtime_error(printable(message)) {}
};

}  // namespace aif
