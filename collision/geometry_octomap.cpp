// octomap: an OctoMap occupancy tree (.bt binary or .ot full file) as FCL's octree; its occupied
// leaves are the obstacle. A file OctoMap cannot read, or a tree that is not an occupancy OcTree, is
// one line naming the file. The one file of the project that holds OctoMap's types.
#include <fcl/geometry/octree/octree.h>
#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "collision/builder_util.h"
#include "collision/geometry_registry.h"
#include "core/error.h"
#include "core/input_file.h"

namespace swarmform::collision {

using core::ParamKind;

struct OctreeData {
  std::shared_ptr<const octomap::OcTree> tree;
};

std::shared_ptr<fcl::CollisionGeometryd> fclOctree(const OctreeData& data) {
  if (!data.tree) throw std::invalid_argument("the octree is empty");
  return std::make_shared<fcl::OcTreed>(data.tree);
}

namespace {

constexpr std::uintmax_t kMaxOctreeFileBytes = 256u << 20;

// OctoMap reports on stdout and stderr while it reads (its debug line, its errors, through both the
// C streams and std::cout/cerr); that would break the one-line error rule and a command's output, so
// both descriptors go to /dev/null for the read. Not concurrent with other output (scenario loading).
class SilencedOutput {
 public:
  SilencedOutput() : cout_(std::cout.rdbuf(sink_.rdbuf())), cerr_(std::cerr.rdbuf(sink_.rdbuf())) {
    std::fflush(stdout);
    std::fflush(stderr);
    null_ = ::open("/dev/null", O_WRONLY);
    if (null_ >= 0) {
      saved_out_ = ::dup(1);
      saved_err_ = ::dup(2);
      ::dup2(null_, 1);
      ::dup2(null_, 2);
    }
  }
  ~SilencedOutput() {
    std::fflush(stdout);
    std::fflush(stderr);
    if (null_ >= 0) {
      if (saved_out_ >= 0) ::dup2(saved_out_, 1), ::close(saved_out_);
      if (saved_err_ >= 0) ::dup2(saved_err_, 2), ::close(saved_err_);
      ::close(null_);
    }
    std::cout.rdbuf(cout_);
    std::cerr.rdbuf(cerr_);
  }
  SilencedOutput(const SilencedOutput&) = delete;
  SilencedOutput& operator=(const SilencedOutput&) = delete;

 private:
  std::ostringstream sink_;
  std::streambuf* cout_;
  std::streambuf* cerr_;
  int null_ = -1, saved_out_ = -1, saved_err_ = -1;
};

std::shared_ptr<const octomap::OcTree> readTree(const std::string& path, const std::string& bytes) {
  SilencedOutput quiet;
  const bool binary = path.size() >= 3 && path.compare(path.size() - 3, 3, ".bt") == 0;
  std::istringstream in(bytes, std::ios::binary);
  if (binary) {
    auto tree = std::make_shared<octomap::OcTree>(0.1);
    if (!tree->readBinary(in)) return nullptr;
    return tree;
  }
  std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(in));
  auto* tree = dynamic_cast<octomap::OcTree*>(any.get());
  if (tree == nullptr) return nullptr;
  any.release();
  return std::shared_ptr<const octomap::OcTree>(tree);
}

}  // namespace

void registerOctomapGeometry(GeometryRegistry& registry) {
  GeometryInfo info{
      "octomap",
      "an OctoMap occupancy tree (.bt or .ot): its occupied voxels, placed by a pose (metres)",
      {build::key("file", ParamKind::kText, "", "", "the OctoMap file (.bt binary, .ot full), relative to the scenario"),
       build::key("position", ParamKind::kList, "[0, 0, 0]", "m", "[x, y, z]: where the tree's origin goes"),
       build::key("rpy", ParamKind::kList, "[0, 0, 0]", "rad", "[roll, pitch, yaw]: rotation about the tree's origin")},
      [](const EntryReader& entry, std::vector<Obstacle>& out) {
        const std::string file = entry.resolve(entry.text("file"));
        core::checkInputFile(file, "the OctoMap file", kMaxOctreeFileBytes);
        std::ifstream in(file, std::ios::binary);
        std::ostringstream bytes;
        bytes << in.rdbuf();
        const auto fail = [&](const std::string& problem) {
          throw core::InputError(file, 0,
                                 "the OctoMap " + problem + " (referenced from " + entry.source().file + ":" +
                                     std::to_string(entry.line("file")) + ")",
                                 "an OctoMap OcTree file (.bt or .ot)");
        };
        std::shared_ptr<const octomap::OcTree> tree;
        try {
          tree = readTree(file, bytes.str());
        } catch (const std::exception& e) {
          fail(std::string("cannot be read (") + e.what() + ")");
        }
        if (!tree) fail("cannot be read (not an OcTree file, or a damaged one)");
        if (tree->size() == 0) fail("holds no voxels");
        auto data = std::make_shared<OctreeData>();
        data->tree = std::move(tree);
        Solid s;
        s.kind = Solid::Kind::kOctree;
        s.octree = std::move(data);
        s.pose = build::readPose(entry, "position");
        build::pushSolid(std::move(s), out);
      },
      GeometryDimensions::kSolid};
  registry.add(std::move(info));
}

}  // namespace swarmform::collision
