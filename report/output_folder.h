#pragma once
// An output folder (a run's or a bench sweep's) belongs to swarmform whole: it records the files it
// wrote in a manifest (kManifestName), so `--force` removes exactly those and nothing a user put
// beside them. A folder swarmform did not write is never touched. Also the guard of a single output
// file (`swarmform replay --out FILE`).
#include <set>
#include <string>

namespace swarmform::report {

// One relative path per line after a header line naming the kind of folder.
inline constexpr const char* kManifestName = "swarmform-files.txt";

enum class FolderKind { kRun, kBench };

class OutputFolder {
 public:
  // Checks that `dir` may receive `kind`'s files and changes nothing: a missing or empty folder may;
  // one that swarmform wrote (its manifest, or an earlier version's summary.json / bench.json) only
  // with `force` (or `resume`, which adds to it); anything else never, nor a swarmform folder in
  // which a file swarmform would write is not listed as its own. `option` is how the user named it
  // ("--out"). Throws core::InputError (one line) saying which and what to do.
  static OutputFolder check(const std::string& dir, FolderKind kind, bool force, bool resume = false,
                            const std::string& option = "--out");

  // Removes the files the manifest lists (not with `resume`), and folders that leave empty, then
  // writes a manifest that already claims every file name the command may write, so an interrupted
  // command leaves a folder --force can clear.
  void prepare();
  // Adds every file that appeared since prepare() to the manifest (call after the last write).
  void commit();

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  FolderKind kind_ = FolderKind::kRun;
  bool resume_ = false;
  bool has_manifest_ = false;
  std::set<std::string> listed_;  // the earlier manifest's entries (or, without one, the known names present)
  std::set<std::string> before_;  // files present after prepare(): the user's, kept as they are
};

// Whether the manifest of the folder holding `file` lists it (a file a swarmform command wrote there).
bool listedInManifest(const std::string& file);

// Whether `path` may be written as a page of `swarmform replay`: a missing file may; an earlier
// page of `swarmform replay` only with `force`; a run's own replay.html (listed in its folder's
// manifest) or any other file never. Throws core::InputError naming `option`.
void checkOutputPage(const std::string& path, bool force, const std::string& option = "--out");

}  // namespace swarmform::report
