// aif: the hybrid active-inference collect-and-return robot on Bullet.
// Bad input of any kind ends with one line on stderr and exit status 2; any other failure
// (a figure cairo cannot draw, a full disk) with one line and exit status 1, never an uncaught
// exception (which would abort with a core dump and no clear message). Every such line reads
// "aif: <where>: <what>" (a warning "aif: warning: <where>: <what>"), see docs/outputs.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "aif/error.hpp"
#include "aif/version.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"aif: a hybrid active-inference agent in a 3D (Bullet) physical world"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("aif ") + aif::version() + " (commit " + aif::source_commit() + ")",
                       "print the version and the source commit, and exit");
  std::map<CLI::App*, aif::cli::Action> actions;
  auto add = [&](aif::cli::Action (*reg)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    aif::cli::Action a = reg(app);
    actions[app.get_subcommands({})[before]] = std::move(a);
  };
  add(aif::cli::register_run);
  add(aif::cli::register_config);
  add(aif::cli::register_scene);
  add(aif::cli::register_bench);
  add(aif::cli::register_soak);
#ifdef AIF_WITH_RENDER
  add(aif::cli::register_view);
  add(aif::cli::register_render);
#endif
  add(aif::cli::register_eval);
  add(aif::cli::register_report);
  add(aif::cli::register_fit);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ValidationError& e) {
    // A value our checks refused (common.hpp): the message names the option, "--jobs: ...".
    std::fprintf(stderr, "aif: %s\n", e.what());
    return 2;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "aif: command line: %s\n", e.what());
    return 2;
  }
  try {
    for (auto& [cmd, action] : actions)
      if (cmd->parsed()) return action();
  } catch (const aif::InputError& e) {
    std::fprintf(stderr, "aif: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Anything else is a failure of the run, not of the input: one line, status 1.
    std::fprintf(stderr, "aif: %s\n", e.what());
    return 1;
  }
  return 0;
}
