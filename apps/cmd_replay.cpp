// swarmform replay: one page playing several runs' replay.html in sync (docs/replay.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "core/error.h"
#include "core/input_file.h"
#include "report/output_folder.h"
#include "report/replay.h"

namespace swarmform::apps {

namespace {

struct ReplayArgs {
  std::vector<std::string> dirs;
  std::string out = "replay.html";
  std::string title;
  bool force = false;
};

int replayCommand(const ReplayArgs& a) {
  report::checkOutputPage(a.out, a.force);  // before reading anything: a refused page costs nothing
  std::vector<std::string> runs;
  for (const std::string& dir : a.dirs) {
    const std::filesystem::path page = std::filesystem::path(dir) / "replay.html";
    core::checkInputFile(page.string(), "the replay page", core::kMaxDataFileBytes);
    std::ifstream in(page, std::ios::binary);
    if (!in)
      throw core::InputError(page.string(), 0, "cannot read", "a run folder written by `swarmform run` (without --no-replay)");
    std::ostringstream text;
    text << in.rdbuf();
    runs.push_back(report::extractReplayData(text.str(), page.string()));
  }
  const std::string title = a.title.empty() ? "swarmform replay: " + std::to_string(runs.size()) + " runs" : a.title;
  const std::string html = report::replayPage(runs, title);
  std::ofstream out(a.out, std::ios::binary);
  out << html;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + a.out + "'");
  std::printf("%zu runs in %s\n", runs.size(), a.out.c_str());
  return 0;
}

}  // namespace

Command addReplayCommand(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Write one page that plays several runs in sync (e.g. two planners or controllers on one scenario),\n"
      "side by side, from the replay.html in each run folder. Exit code: 0 written, 2 bad input.");
  cmd->add_option("dirs", args->dirs, "Run folders (each with the replay.html that `swarmform run` writes)")
      ->required();
  cmd->add_option("--out", args->out, "The page to write (default replay.html)");
  cmd->add_flag("--force", args->force, "Replace an earlier page of `swarmform replay` (never any other file)");
  cmd->add_option("--title", args->title, "Page title (default \"swarmform replay: N runs\")");
  return {cmd, [args](const GlobalOptions&) { return replayCommand(*args); }};
}

}  // namespace swarmform::apps
