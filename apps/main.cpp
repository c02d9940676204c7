// swarmform: plan a global path for a swarm, fly it, and self-organise into a shape.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/parse_error.h"
#include "planners/registry.h"
#if SWARMFORM_WITH_OMPL
#include "planners/ompl/ompl_planners.h"
#endif

namespace {

constexpr int kExitBadInput = 2;

// Under an MPI launcher every rank parses the same command line: only the first one reports a
// mistake in it (the launcher's own variables say which rank this is, before MPI is started).
bool quietMpiRank() {
  for (const char* var : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}) {
    const char* v = std::getenv(var);
    if (v != nullptr) return std::string(v) != "0";
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace swarmform::apps;
  CLI::App app{"swarmform " SWARMFORM_VERSION
               ": global path planning + distributed shape formation for robot swarms.\n"
               "Plans a path (grid A*, OMPL planners, plugins), flies an N-agent swarm along it and lets it\n"
               "self-organise into a shape (shape discrete layers). Run `swarmform SUBCOMMAND --help`."};
  app.set_version_flag("--version", SWARMFORM_VERSION);
  app.require_subcommand(1);
  // Global options are accepted before or after the subcommand (git-style): an option a subcommand
  // does not know falls through to the app.
  app.fallthrough();
  GlobalOptions global;
  app.add_option("--plugin", global.plugins,
                 "Shared library registering more planners, geometries, controllers, metrics or shape sources "
                 "(repeatable; before or after the subcommand; a bare name is looked up in SWARMFORM_PLUGIN_PATH); "
                 "see docs/plugins.md")
      ->type_name("PATH.so");

  std::vector<Command> commands = {addRunCommand(app), addScoreCommand(app), addPlanCommand(app),
                                   addListCommand(app), addBenchCommand(app),
                                   addReplayCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0 (CLI11 prints them); real parse errors exit 2 with one line.
    if (e.get_exit_code() == 0) return app.exit(e);
    if (quietMpiRank()) return kExitBadInput;
    std::fprintf(stderr, "error: %s\n",
                 describeParseError(e, app, std::vector<std::string>(argv + 1, argv + argc)).c_str());
    return kExitBadInput;
  }
  try {
#if SWARMFORM_WITH_OMPL
    swarmform::ompl_planners::registerOmplPlanners(swarmform::planners::PlannerRegistry::instance());
#endif
    loadPlugins(global.plugins);
    for (const Command& command : commands) {
      if (command.subcommand->parsed()) return command.run(global);
    }
  } catch (const std::exception& e) {  // input errors, invalid arguments and the rest: one line, exit 2
    if (!quietMpiRank()) std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  return kExitBadInput;
}
