#pragma once
// Command-line parse errors in the one-line form every other error has:
// `error: what is wrong (expected ...)`, so `swarmform frobnicate` or `run --seed -1` read like the rest.
#include <string>
#include <vector>

namespace CLI {
class App;
class ParseError;
}  // namespace CLI

namespace swarmform::apps {

// `text` as a message quotes it: at most 80 characters, then "... (N bytes)", so a 10 MB argument
// does not make a 10 MB error line.
std::string quotedForMessage(const std::string& text);

// One line (no trailing newline) for a CLI11 parse error of `app` given `args` (argv without argv[0]).
std::string describeParseError(const CLI::ParseError& e, const CLI::App& app, const std::vector<std::string>& args);

}  // namespace swarmform::apps
