#pragma once
// Every file swarmform reads as input goes through here first (issue 32): it must be a regular file
// (not a directory, a FIFO or a device such as /dev/zero, which would be read until memory runs out)
// and no larger than a stated limit, checked before a byte is read. docs/reliability.md lists the limits.
#include <cstdint>
#include <string>
#include <vector>

namespace swarmform::core {

// YAML documents (scenario, bench config, shape file, ROS map YAML): their tree costs about a hundred
// times the text in memory, so the limit is lower than for data files.
inline constexpr std::uintmax_t kMaxYamlFileBytes = 16u << 20;  // 16 MiB
// Every other input: CSV (trajectories, placements, positions, runs.csv, progress.csv), images,
// GeoJSON, MovingAI maps, replay pages.
inline constexpr std::uintmax_t kMaxDataFileBytes = 256u << 20;  // 256 MiB

// Throws InputError(path, 0, ...) naming `what` ("the scenario file") when `path` exists but is not a
// regular file, or is larger than `max_bytes`. A missing path passes: the caller's open reports it.
void checkInputFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes);

// checkInputFile, then the whole file's bytes; InputError "cannot open WHAT (reason)" when it
// cannot be opened.
std::string readInputFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes);

// The output side (issue 32): before a command writes into `dir`, every entry there that it could
// open is checked. An entry that is a FIFO, socket or device (or a symlink to one) would block the
// write or be read back without end; a folder where a file goes would fail half way through. Throws
// InputError naming the entry when `dir` holds such an entry: any FIFO, socket or device, and a
// folder whose name is in `file_names` or ends in one of `file_exts` (".png"). A missing `dir` passes.
void checkOutputEntries(const std::string& dir, const std::vector<std::string>& file_names,
                        const std::vector<std::string>& file_exts = {});

// "16 MiB", "256 MiB" (whole MiB), else "N bytes": the limit as messages state it.
std::string byteLimitText(std::uintmax_t bytes);

}  // namespace swarmform::core
