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
Action register_soak(CLI::App& app);    // cmd_soak.cpp (memory over a million steps)
Action register_view(CLI::App& app);    // cmd_view.cpp (window)
Action register_render(CLI::App& app);  // cmd_render.cpp (offscreen video)
Action register_eval(CLI::App& app);    // cmd_eval.cpp (many episodes)
Action register_report(CLI::App& app);  // cmd_report.cpp (tables and plots)
Action register_fit(CLI::App& app);     // cmd_fit.cpp (voice weights from behaviour)
Action register_recovery(CLI::App& app);  // cmd_recovery.cpp (can the fit be trusted?)
// `aif scene random` under the scene command; its action returns -1 unless it was parsed.
Action register_scene_random(CLI::App& scene);  // cmd_scene_random.cpp
Action register_scene_import(CLI::App& scene);  // cmd_scene_import.cpp (floor plans), as random

}  // namespace aif::cli
