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
    for (std::size_t k = 0; ok && k < words.size(); ++k) {
      const std::string& w = words[k];
      ok = k == 0 || !w.empty();  // the value itself may be empty (`--emit-slurm ''`)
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

// Every word longer than the quoting limit cut (CLI11 echoes the argument as typed).
std::string cutLongWords(const std::string& line) {
  std::string out, word;
  const auto flush = [&] {
    out += quotedForMessage(word);
    word.clear();
  };
  for (const char c : line) {
    if (c == ' ' || c == ':') {
      flush();
      out += c;
    } else {
      word += c;
    }
  }
  flush();
  return out;
}

bool isNumber(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// What a CLI11 type name asks for, in words.
std::string typeInWords(const std::string& type_name) {
  if (type_name == "INT") return "a whole number";
  if (type_name == "UINT") return "a whole number >= 0";
  if (type_name == "FLOAT") return "a number";
  if (type_name.empty()) return "a value of the option's kind";
  return "a valid " + type_name;
}

// The innermost parsed (sub)command.
const CLI::App* innermost(const CLI::App& app) {
  const CLI::App* at = &app;
  for (;;) {
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : at->get_subcommands([](const CLI::App*) { return true; }))
      if (sub->parsed()) next = sub;
    if (next == nullptr) return at;
    at = next;
  }
}

// "INT" for an int option ("INT:INT in [1 - 256]" with its validators), "" when not found.
std::string optionType(const CLI::App& app, const std::string& name) {
  const CLI::Option* opt = innermost(app)->get_option_no_throw(name);
  if (opt == nullptr) return "";
  const std::string full = opt->get_type_name();
  return full.substr(0, full.find(':'));
}

std::string describe(const CLI::ParseError& e, const CLI::App& app, const std::vector<std::string>& args);

}  // namespace

std::string quotedForMessage(const std::string& text) {
  constexpr std::size_t kLimit = 80;
  if (text.size() <= kLimit) return text;
  return text.substr(0, kLimit) + "... (" + std::to_string(text.size()) + " bytes)";
}

std::string describeParseError(const CLI::ParseError& e, const CLI::App& app, const std::vector<std::string>& args) {
  return cutLongWords(describe(e, app, args));
}

namespace {

std::string describe(const CLI::ParseError& e, const CLI::App& app, const std::vector<std::string>& args) {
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
    if (r->value.empty()) return name + ": the value is empty (expected a number " + expected + "; " + hint + ")";
    const std::string type = optionType(app, name);
    const bool whole = type == "INT" || type == "UINT";
    if (!isNumber(r->value) || (whole && r->value.find_first_not_of("+-0123456789") != std::string::npos))
      return name + " " + r->value + ": not " + (whole ? "a whole number" : "a number") + " (expected " +
             (whole ? "a whole number " : "a number ") + expected + "; " + hint + ")";
    // A value equal to the lower bound fails only a strict bound (CLI11's PositiveNumber).
    if (r->value == r->lo || std::strtod(r->value.c_str(), nullptr) == std::strtod(r->lo.c_str(), nullptr))
      if (isHuge(hi)) expected = "> " + lo;
    return name + " " + r->value + ": out of range (expected " + expected + "; " + hint + ")";
  }
  // "Could not convert: --threads = 1.5" -> "--threads 1.5: not a whole number (...)".
  const std::string convert = "Could not convert: ";
  if (what.rfind(convert, 0) == 0) {
    const std::string rest = what.substr(convert.size());
    const std::size_t eq = rest.find(" = ");
    const std::string name = eq == std::string::npos ? rest : rest.substr(0, eq);
    const std::string value = eq == std::string::npos ? std::string() : rest.substr(eq + 3);
    const std::string type = optionType(app, name);
    const bool whole = type == "INT" || type == "UINT";
    return name + " " + value + ": not " + typeInWords(type) + (whole ? " (or too large)" : "") + " (" + hint + ")";
  }
  // "The following argument(s) was/were not expected: --frob" -> "unknown argument --frob".
  for (const char* prefix : {"The following argument was not expected: ", "The following arguments were not expected: ",
                             "The following argument were not expected: ", "The following arguments was not expected: "}) {
    if (what.rfind(prefix, 0) == 0) return "unknown argument " + what.substr(std::strlen(prefix)) + " (" + hint + ")";
  }
  return what + " (" + hint + ")";
}

}  // namespace
}  // namespace swarmform::apps
