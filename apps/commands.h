#pragma once
// Subcommands of the swarmform CLI, one file each (run, score, plan, list, bench, replay).
// A registrar adds its subcommand to the app and returns what to run when it was chosen.
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace swarmform::apps {

// Options every subcommand sees (set before any subcommand runs).
struct GlobalOptions {
  std::vector<std::string> plugins;  // --plugin PATH (repeatable)
};

struct Command {
  CLI::App* subcommand = nullptr;
  // Returns the process exit code: 0 success, 1 failed run (e.g. no path), 2 bad input.
  std::function<int(const GlobalOptions&)> run;
};

Command addRunCommand(CLI::App& app);
Command addScoreCommand(CLI::App& app);
Command addPlanCommand(CLI::App& app);
Command addListCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addReplayCommand(CLI::App& app);

// Loads each --plugin library into the process-wide registries (a bare name is looked up in the
// directories of SWARMFORM_PLUGIN_PATH; throws with a one-line message), and installs loadScenarioPlugin as the loader of scenarios' `plugins:` lists (sim::setPluginLoader),
// before any subcommand loads a scenario.
void loadPlugins(const std::vector<std::string>& paths);
// One scenario plugin into the process-wide registries; a library named again (by any spelling of its
// path) is not loaded twice.
void loadScenarioPlugin(const std::string& path);

}  // namespace swarmform::apps
