#pragma once
// The one error type for bad input anywhere in swarmform (docs/reliability.md).
// what() is a single line: "file:line: what is wrong (expected ...)". The CLI prints it and exits 2.
#include <stdexcept>
#include <string>

namespace swarmform::core {

class InputError : public std::runtime_error {
 public:
  // line <= 0 means "no line": the message reads "file: problem (expected ...)".
  // An empty `expected` drops the parenthesis.
  InputError(const std::string& file, int line, const std::string& problem, const std::string& expected = "")
      : std::runtime_error(format(file, line, problem, expected)),
        file_(file),
        line_(line),
        problem_(problem),
        expected_(expected) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  // The parts of the message, so a caller can report the same problem against another place.
  const std::string& problem() const { return problem_; }
  const std::string& expected() const { return expected_; }

  static std::string format(const std::string& file, int line, const std::string& problem,
                            const std::string& expected) {
    std::string s = file.empty() ? std::string("<input>") : file;
    // append() rather than `":" + std::to_string(...)`: GCC 12 reports a false -Wrestrict on the latter.
    if (line > 0) s.append(":").append(std::to_string(line));
    s.append(": ").append(problem);
    if (!expected.empty()) s.append(" (expected ").append(expected).append(")");
    return s;
  }

 private:
  std::string file_;
  int line_;
  std::string problem_, expected_;
};

}  // namespace swarmform::core
