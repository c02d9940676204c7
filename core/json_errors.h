#pragma once
// nlohmann::json's own exceptions turned into the project's input error at a loader's boundary.
// Its parser throws parse_error for bad syntax and invalid UTF-8, but out_of_range (id 406) for a
// number too large for a double ("1e999999999"): a loader catching only parse_error lets that one
// escape with the library's raw text. jsonInputError handles every kind, with the line of the input.
#include <algorithm>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "core/error.h"

namespace swarmform::core {

// The library's message without its "[json.exception.<kind>.<id>] " prefix.
inline std::string jsonErrorText(const nlohmann::json::exception& e) {
  const std::string what = e.what();
  const std::size_t close = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && close != std::string::npos ? what.substr(close + 2) : what;
}

// 1-based line of byte offset `byte` (0-based) of `text`.
inline int lineAtByte(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
}

// An InputError for exception `e` thrown while parsing `text` (the contents of `file`); `suffix` is
// appended to the problem (e.g. " (referenced from scenario.yaml:4)"). A number overflow names the
// line of the number (the first occurrence of the literal the library quotes), a syntax error the line
// of its byte; other kinds have no line.
inline InputError jsonInputError(const std::string& file, const std::string& text, const nlohmann::json::exception& e,
                                 const std::string& suffix = "") {
  const std::string message = jsonErrorText(e);
  if (const auto* pe = dynamic_cast<const nlohmann::json::parse_error*>(&e)) {
    const std::size_t byte = pe->byte > 0 ? pe->byte - 1 : 0;
    return InputError(file, lineAtByte(text, byte), "not valid JSON at byte " + std::to_string(pe->byte) + suffix,
                      "well-formed JSON in UTF-8");
  }
  if (e.id == 406) {  // out_of_range.406: "number overflow parsing '<literal>'"
    int line = 0;
    const std::size_t q = message.find('\'');
    if (q != std::string::npos && message.size() > q + 2) {
      const std::string literal = message.substr(q + 1, message.size() - q - 2);
      const std::size_t at = text.find(literal);
      if (at != std::string::npos) line = lineAtByte(text, at);
    }
    return InputError(file, line, message + suffix, "numbers within the range of a double, |x| < 1.8e308");
  }
  return InputError(file, 0, message + suffix);
}

}  // namespace swarmform::core
