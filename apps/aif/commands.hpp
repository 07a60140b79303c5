// One function per subcommand: each registers its options on `app` and returns the action to
// run after parsing (its exit status).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace aif::cli {

using Action = std::function<int()>;

Action register_run(CLI::App& app);
Action register_config(CLI::App& app);
Action register_scene(CLI::App& app);
Action register_bench(CLI::App& app);

}  // namespace aif::cli
