#include "core/input_file.h"

#include <algorithm>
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

void checkOutputEntries(const std::string& dir, const std::vector<std::string>& file_names,
                        const std::vector<std::string>& file_exts) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  const char* expected = "a regular file or nothing at this path (remove it or choose another --out)";
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    std::error_code sec;
    const fs::file_status st = fs::status(p, sec);  // follows symlinks; a dangling one is replaced
    if (sec || !fs::exists(st) || fs::is_regular_file(st)) continue;
    if (fs::is_directory(st)) {
      const std::string name = p.filename().string(), ext = p.extension().string();
      if (std::find(file_names.begin(), file_names.end(), name) != file_names.end() ||
          (!ext.empty() && std::find(file_exts.begin(), file_exts.end(), ext) != file_exts.end()))
        throw InputError(p.string(), 0, "is a folder where swarmform writes a file; refusing to write the outputs", expected);
      continue;
    }
    throw InputError(p.string(), 0,
                     "is not a regular file (a FIFO, socket or device) in the output folder; refusing to write the outputs",
                     expected);
  }
}

}  // namespace swarmform::core
