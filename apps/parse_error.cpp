// CLI11's messages are multi-line or name internals ("A subcommand is required", a range ending in
// DBL_MAX written out in 300 digits); users get one line naming what they typed and what is expected.
#include "apps/parse_error.h"

#include <CLI/CLI.hpp>

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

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

// CLI11's range message, "[NAME[:] ]Value V not in range LO to HI", in its parts (no <regex>: it
// doubled this file's compile time).
struct RangeMessage {
  std::string name, value, lo, hi;
};

std::optional<RangeMessage> parseRangeMessage(const std::string& what) {
  for (std::size_t at = what.find("Value "); at != std::string::npos; at = what.find("Value ", at + 1)) {
    std::vector<std::string> words;
    std::size_t from = at + 6;
    for (;;) {
      const std::size_t space = what.find(' ', from);
      words.push_back(what.substr(from, space == std::string::npos ? std::string::npos : space - from));
      if (space == std::string::npos) break;
      from = space + 1;
    }
    bool ok = words.size() == 7 && words[1] == "not" && words[2] == "in" && words[3] == "range" && words[5] == "to";
    for (const std::string& w : words) {
      ok = ok && !w.empty();
      for (const char c : w) ok = ok && std::isspace(static_cast<unsigned char>(c)) == 0;
    }
    if (!ok) continue;
    std::string name = what.substr(0, at);
    if (!name.empty() && name.back() == ' ') name.pop_back();
    if (!name.empty() && name.back() == ':') name.pop_back();
    return RangeMessage{name, words[0], words[4], words[6]};
  }
  return std::nullopt;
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
  if (const std::optional<RangeMessage> r = parseRangeMessage(what)) {
    const std::string name = r->name.empty() ? "value" : r->name;
    const std::string lo = trimZeros(r->lo), hi = trimZeros(r->hi);
    std::string expected;
    if (isHuge(hi)) {
      expected = ">= " + lo;
    } else if (isHuge(lo)) {
      expected = "<= " + hi;
    } else {
      expected = "in [" + lo + ", " + hi + "]";
    }
    return name + " = " + r->value + " is out of range (expected " + expected + "; " + hint + ")";
  }
  // "The following argument(s) was/were not expected: --frob" -> "unknown argument --frob".
  for (const char* prefix : {"The following argument was not expected: ", "The following arguments were not expected: ",
                             "The following argument were not expected: ", "The following arguments was not expected: "}) {
    if (what.rfind(prefix, 0) == 0) return "unknown argument " + what.substr(std::strlen(prefix)) + " (" + hint + ")";
  }
  return what + " (" + hint + ")";
}

}  // namespace swarmform::apps
