#include "report/output_folder.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>
#include <vector>

#include "core/error.h"
#include "core/input_file.h"

namespace swarmform::report {

namespace fs = std::filesystem;
using core::InputError;

namespace {

constexpr const char* kHeader = "swarmform-files 1 ";  // + kind

const char* kindName(FolderKind kind) { return kind == FolderKind::kRun ? "run" : "bench"; }
const char* whatItHolds(FolderKind kind) { return kind == FolderKind::kRun ? "an earlier run" : "an earlier sweep"; }

// Every top-level file a command of this kind may write. Folders (bench) are claimed by prefix.
const std::vector<std::string>& knownFiles(FolderKind kind) {
  static const std::vector<std::string> run = [] {
    std::vector<std::string> v = {"summary.json", "metrics.csv", "trajectories.csv", "path.csv",
                                  "plans.csv",    "uncertainty.csv", "replay.html"};
    for (const char* fig : {"fig_path", "fig_trajectories", "fig_metrics"})
      for (const char* ext : {".png", ".svg", ".pdf"}) v.push_back(std::string(fig) + ext);
    return v;
  }();
  static const std::vector<std::string> bench = {"bench.json",   "runs.csv",     "progress.csv", "summary.md",
                                                 "summary.csv",  "summary.json", "summary.html", "results.log",
                                                 "axis.md",      "axis.csv"};
  return kind == FolderKind::kRun ? run : bench;
}

const std::vector<std::string>& knownFolders(FolderKind kind) {
  static const std::vector<std::string> none, bench = {"plots", "ompl", "runs", "slurm", "shards"};
  return kind == FolderKind::kRun ? none : bench;
}

// Every regular file (or symlink) under root, as a generic relative path.
std::set<std::string> filesUnder(const fs::path& root) {
  std::set<std::string> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_directory(ec)) continue;
    files.insert(it->path().lexically_relative(root).generic_string());
  }
  return files;
}

// The manifest's kind and entries; nullopt-like (false) when there is none or it is not one.
bool readManifest(const fs::path& root, std::string& kind, std::set<std::string>& entries) {
  std::ifstream in(root / kManifestName, std::ios::binary);
  if (!in) return false;
  std::string line;
  if (!std::getline(in, line) || line.rfind(kHeader, 0) != 0) return false;
  kind = line.substr(std::string(kHeader).size());
  while (std::getline(in, line))
    if (!line.empty() && line.find("..") == std::string::npos && line[0] != '/') entries.insert(line);
  return true;
}

// An earlier version's folder (before manifests): a summary.json (run) / bench.json (bench) that
// swarmform wrote, recognised by the keys it always writes.
bool legacyFolder(const fs::path& root, FolderKind kind) {
  std::ifstream in(root / (kind == FolderKind::kRun ? "summary.json" : "bench.json"), std::ios::binary);
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("version")) return false;
  return kind == FolderKind::kRun ? j.contains("seed") && j.contains("scenario")
                                  : j.contains("seeds") && j.contains("planners");
}

bool strictlyInside(const fs::path& p, const fs::path& root) {
  const fs::path rel = p.lexically_relative(root);
  return !rel.empty() && rel != "." && *rel.begin() != "..";
}

// True when every folder between root and root/rel is a real folder inside root (none a symlink):
// the only entries --force may remove, whatever a damaged or hostile manifest lists.
bool removableEntry(const fs::path& root, const std::string& rel) {
  const fs::path r(rel);
  if (rel.empty() || r.is_absolute() || r.has_root_name() || r.has_root_directory()) return false;
  fs::path p = root;
  std::error_code ec;
  for (auto it = r.begin(); it != r.end(); ++it) {
    if (*it == ".." || *it == "." || it->empty()) return false;
    if (std::next(it) == r.end()) break;
    p /= *it;
    if (fs::is_symlink(p, ec) || !fs::is_directory(fs::symlink_status(p, ec))) return false;
  }
  return true;
}

bool knownName(FolderKind kind, const std::string& rel) {
  for (const std::string& f : knownFiles(kind))
    if (rel == f) return true;
  for (const std::string& d : knownFolders(kind))
    if (rel.rfind(d + "/", 0) == 0) return true;
  return false;
}

void writeManifest(const fs::path& root, FolderKind kind, const std::set<std::string>& entries) {
  std::ostringstream text;
  text << kHeader << kindName(kind) << "\n";
  for (const std::string& e : entries) text << e << "\n";
  const fs::path path = root / kManifestName;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text.str()) || !out.flush())
    throw InputError(path.string(), 0, "cannot write the file", "a writable folder");
}

}  // namespace

OutputFolder OutputFolder::check(const std::string& dir, FolderKind kind, bool force, bool resume,
                                 const std::string& option) {
  OutputFolder folder;
  folder.dir_ = dir;
  folder.kind_ = kind;
  folder.resume_ = resume;
  const std::string who = option + " '" + dir + "'";
  std::error_code ec;
  const fs::path root(dir);
  if (!fs::exists(root, ec)) return folder;
  if (!fs::is_directory(root, ec)) throw InputError(who, 0, "is a file, not a folder (choose another " + option + ")");
  const std::set<std::string> present = filesUnder(root);
  if (present.empty()) return folder;
  // A FIFO, socket or device among the entries (or a symlink to one) would block the reads below and
  // the writes (summary.md linked to /dev/zero was read back without end); a folder where an output
  // file goes would fail after half of them (issue 32). Refused before anything is read or written.
  if (kind == FolderKind::kRun)
    core::checkOutputEntries(dir, {kManifestName}, {".json", ".csv", ".html", ".png", ".svg", ".pdf"});
  else
    core::checkOutputEntries(dir, {kManifestName});
  std::string manifest_kind;
  std::set<std::string> listed;
  folder.has_manifest_ = readManifest(root, manifest_kind, listed);
  if (folder.has_manifest_ && manifest_kind != kindName(kind))
    throw InputError(who, 0,
                     std::string("holds swarmform ") + (manifest_kind == "run" ? "run" : "bench") +
                         " outputs, not a " + (kind == FolderKind::kRun ? "run's" : "sweep's") + " (choose another " + option + ")");
  if (!folder.has_manifest_) {
    if (!legacyFolder(root, kind))
      throw InputError(who, 0, "the folder is not empty and was not written by swarmform; refusing to touch it (choose "
                               "another " + option + ")");
    for (const std::string& f : present)  // an earlier version wrote the known names only
      if (knownName(kind, f)) listed.insert(f);
  }
  // A file swarmform would write that it did not write: the user's, never overwritten.
  for (const std::string& f : present)
    if (knownName(kind, f) && listed.count(f) == 0)
      throw InputError(who, 0, "'" + f + "' was not written by swarmform (it is not in " + kManifestName +
                                   "); refusing to overwrite it (move it away or choose another " + option + ")");
  if (!force && !resume)
    throw InputError(who, 0,
                     std::string("the folder holds ") + whatItHolds(kind) + " (" +
                         (folder.has_manifest_ ? std::string(kManifestName)
                                               : kind == FolderKind::kRun ? "summary.json" : "bench.json") +
                         "); pass --force to replace it" + (kind == FolderKind::kBench ? ", --resume to continue it," : "") +
                         " or choose another " + option);
  folder.listed_ = std::move(listed);
  return folder;
}

void OutputFolder::prepare() {
  const fs::path root(dir_);
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec || !fs::is_directory(root, ec))
    throw InputError(dir_, 0, "cannot create the output folder", "a writable folder");
  if (!resume_) {
    for (const std::string& rel : listed_) {
      if (!removableEntry(root, rel)) continue;
      fs::path p = root / rel;
      fs::remove(p, ec);
      // Folders the removal left empty go too (up to, not including, root; real folders only).
      for (p = p.parent_path(); strictlyInside(p, root); p = p.parent_path())
        if (fs::is_symlink(p, ec) || !fs::is_empty(p, ec) || !fs::remove(p, ec)) break;
    }
    listed_.clear();
  }
  before_ = filesUnder(root);
  for (const std::string& rel : listed_) before_.erase(rel);  // resume: ours already
  before_.erase(kManifestName);
  std::set<std::string> claimed = listed_;
  for (const std::string& f : knownFiles(kind_)) claimed.insert(f);
  writeManifest(root, kind_, claimed);
}

void OutputFolder::commit() {
  const fs::path root(dir_);
  std::set<std::string> entries = listed_;
  for (const std::string& f : filesUnder(root))
    if (before_.count(f) == 0 && f != kManifestName) entries.insert(f);
  writeManifest(root, kind_, entries);
}

bool listedInManifest(const std::string& file) {
  const fs::path p(file);
  std::string kind;
  std::set<std::string> entries;
  return readManifest(p.has_parent_path() ? p.parent_path() : fs::path("."), kind, entries) &&
         entries.count(p.filename().string()) != 0;
}

void checkOutputPage(const std::string& path, bool force, const std::string& option) {
  const std::string who = option + " '" + path + "'";
  std::error_code ec;
  const fs::path p(path);
  if (!fs::exists(p, ec)) return;
  if (fs::is_directory(p, ec)) throw InputError(who, 0, "is a folder, not a file", "a file name, e.g. replay.html");
  // A run's own page is part of its folder.
  std::string kind;
  std::set<std::string> entries;
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  bool run_page = readManifest(parent, kind, entries) && entries.count(p.filename().string()) != 0;
  if (!run_page && p.filename() == "replay.html" && legacyFolder(parent, FolderKind::kRun)) {
    run_page = true;
    kind = "run";
  }
  if (run_page)
    throw InputError(who, 0, "is a file of the swarmform " + kind + " folder '" + parent.string() +
                                 "'; refusing to overwrite it (choose another " + option + ")");
  std::ifstream in(p, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  // A page of `swarmform replay` names its generator and has no run folder around it.
  const bool ours = head.find("<meta name=\"generator\" content=\"swarmform\">") != std::string::npos;
  if (!ours)
    throw InputError(who, 0, "the file exists and was not written by `swarmform replay`; refusing to overwrite it (choose another " +
                         option + ")");
  if (!force)
    throw InputError(who, 0, "holds an earlier replay page; pass --force to replace it or choose another " + option);
}

}  // namespace swarmform::report
