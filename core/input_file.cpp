#include "core/input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace swarmform::core {

namespace fs = std::filesystem;

std::string byteLimitText(std::uintmax_t bytes) {
  if (bytes > 0 && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

namespace {
std::uintmax_t checkedSize(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // follows symlinks: a link to a file is fine
  if (ec || !fs::exists(st)) return 0;  // missing: the caller's open says so in its own words
  if (fs::is_directory(st)) throw InputError(path, 0, what + " is a directory", "a regular file");
  if (!fs::is_regular_file(st))
    throw InputError(path, 0, what + " is not a regular file (a FIFO, socket or device)", "a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path, 0, "cannot read the size of " + what, "a readable file");
  if (size > max_bytes)
    throw InputError(path, 0, what + " is " + std::to_string(size) + " bytes, over the input limit of " + byteLimitText(max_bytes),
                     "a file of at most " + byteLimitText(max_bytes));
  return size;
}
}  // namespace

void checkInputFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  checkedSize(path, what, max_bytes);
}

std::string readInputFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  const std::uintmax_t size = checkedSize(path, what, max_bytes);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const std::string reason = errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "";
    throw InputError(path, 0, "cannot open " + what + reason, "a readable file");
  }
  std::string text;
  // Read at most its size plus one byte: a file that grew since the check is still bounded.
  text.resize(static_cast<std::size_t>(size) + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputError(path, 0, "cannot read " + what, "a readable file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > size)
    throw InputError(path, 0, what + " grew while it was read", "a file that does not change during the run");
  return text;
}

}  // namespace swarmform::core
