// CLI11's messages are multi-line or name internals ("A subcommand is required", a range ending in
// DBL_MAX written out in 300 digits); users get one line naming what they typed and what is expected.
#include "apps/parse_error.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <regex>
#include <sstream>

namespace swarmform::apps {
namespace {

std::string subcommandList(const CLI::App& app) {
  std::string list;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (!list.empty()) list += ", ";
    list += sub->get_name();
  }
  return list;
}

// The innermost subcommand that was parsed, for the `see ... --help` hint.
std::string helpHint(const CLI::App& app) {
  std::string path = "swarmform";  // not argv[0], which may be a build path
  const CLI::App* at = &app;
  for (;;) {
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : at->get_subcommands([](const CLI::App*) { return true; }))
      if (sub->parsed()) next = sub;
    if (next == nullptr) break;
    path += " " + next->get_name();
    at = next;
  }
  return "see " + path + " --help";
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// A bound this large is no bound for a user: "0 to 1.797693e+308" reads as ">= 0".
bool isHuge(const std::string& number) {
  char* end = nullptr;
  const double v = std::strtod(number.c_str(), &end);
  return end != number.c_str() && std::abs(v) >= 1e15;
}

// "0.000000" -> "0", "1.500000" -> "1.5".
std::string trimZeros(std::string n) {
  if (n.find('.') == std::string::npos || n.find_first_of("eE") != std::string::npos) return n;
  while (!n.empty() && n.back() == '0') n.pop_back();
  if (!n.empty() && n.back() == '.') n.pop_back();
  return n;
}

}  // namespace

std::string describeParseError(const CLI::ParseError& e, const CLI::App& app, const std::vector<std::string>& args) {
  const std::string hint = helpHint(app);
  std::string what = oneLine(e.what());
  bool any_parsed = false;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) any_parsed |= sub->parsed();
  if (!any_parsed) {
    // No subcommand was recognised: name the first word that is not an option.
    for (const std::string& a : args) {
      if (a.empty() || a[0] == '-') continue;
      return "unknown subcommand '" + a + "' (expected one of " + subcommandList(app) + "; " + hint + ")";
    }
    if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr)
      return "no subcommand given (expected one of " + subcommandList(app) + "; " + hint + ")";
  }
  // "--seed: Value -1 not in range 0 to 1.797693e+308" -> "--seed = -1 is out of range (expected >= 0; ...)".
  static const std::regex range(R"(^(.*?):? ?Value (\S+) not in range (\S+) to (\S+)$)");
  std::smatch m;
  if (std::regex_match(what, m, range)) {
    const std::string name = m[1].str().empty() ? "value" : m[1].str();
    const std::string lo = trimZeros(m[3].str()), hi = trimZeros(m[4].str());
    std::string expected;
    if (isHuge(hi)) {
      expected = ">= " + lo;
    } else if (isHuge(lo)) {
      expected = "<= " + hi;
    } else {
      expected = "in [" + lo + ", " + hi + "]";
    }
    return name + " = " + m[2].str() + " is out of range (expected " + expected + "; " + hint + ")";
  }
  // "The following argument(s) was/were not expected: --frob" -> "unknown argument --frob".
  static const std::regex extras(R"(^The following arguments? (?:was|were) not expected: (.*)$)");
  if (std::regex_match(what, m, extras)) return "unknown argument " + m[1].str() + " (" + hint + ")";
  return what + " (" + hint + ")";
}

}  // namespace swarmform::apps
