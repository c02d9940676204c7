#include "core/text_input.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/error.h"

namespace swarmform::core {

std::string withoutByteOrderMark(std::string text) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  return text;
}

void refuseCrOnlyLineEndings(const std::string& text, const std::string& file, const std::string& what) {
  if (text.find('\r') != std::string::npos && text.find('\n') == std::string::npos)
    throw InputError(file, 0, "the " + what + " has CR-only line endings (old Mac text)", "lines ending in LF or CR LF");
}

std::string readTextInput(const std::string& path, const std::string& what, const std::string& expected) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "is a folder, not a " + what, expected);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const std::string reason = errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "";
    throw InputError(path, 0, "cannot open the " + what + reason, expected);
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "cannot read the " + what, expected);
  std::string s = withoutByteOrderMark(text.str());
  refuseCrOnlyLineEndings(s, path, what);
  return s;
}

}  // namespace swarmform::core
