// aif config: print the complete effective config (defaults <- --config <- --set) as YAML.
#include <cstdio>
#include <memory>

#include "aif/config_io.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace aif::cli {

Action register_config(CLI::App& app) {
  auto o = std::make_shared<CommonOptions>();
  CLI::App* cmd = app.add_subcommand("config", "print the complete effective config as YAML");
  add_config_options(*cmd, *o);
  return [o] {
    const Config c = resolve_config(*o);
    std::fputs(config_to_yaml(c).c_str(), stdout);
    return 0;
  };
}

}  // namespace aif::cli
