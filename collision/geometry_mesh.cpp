// mesh: a closed triangle mesh from an STL, OBJ or PLY file (read by assimp), with units, scale and
// pose. Refused with one line naming the file: unreadable, empty, or not watertight (every edge of
// a closed surface is shared by exactly two triangles; an open surface has no inside for the planner).
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

#include "collision/builder_util.h"
#include "collision/geometry_registry.h"
#include "core/error.h"
#include "core/input_file.h"

namespace swarmform::collision {

using core::ParamKind;
using core::Vec3;

namespace {

// The largest mesh file read (bytes): far beyond a building's model, far below what would exhaust memory.
constexpr std::uintmax_t kMaxMeshFileBytes = 256u << 20;

double unitScale(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  if (unit == "in") return 0.0254;
  return 0.3048;  // ft (the declared choices are checked before)
}

// The mesh's vertices (in metres, before the pose) and triangles; `fail` names the file.
template <class Fail>
void readMesh(const std::string& path, double scale, Solid& out, const Fail& fail) {
  Assimp::Importer importer;
  // Identical vertices joined, so edges shared by two triangles share their vertex indices.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    std::string why = importer.GetErrorString();
    for (char& c : why)
      if (c == '\n' || c == '\r') c = ' ';
    fail("is not a readable STL, OBJ or PLY mesh (" + why + ")");
  }
  std::map<std::tuple<double, double, double>, std::uint32_t> index;  // one vertex per position, across sub-meshes
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    std::vector<std::uint32_t> local(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Vec3 q{scale * p.x, scale * p.y, scale * p.z};
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) fail("has a vertex that is not finite");
      const auto [it, added] = index.emplace(std::tuple{q.x, q.y, q.z}, static_cast<std::uint32_t>(out.vertices.size()));
      if (added) out.vertices.push_back(q);
      local[v] = it->second;
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines (SortByPType keeps them apart)
      const std::array<std::uint32_t, 3> t{local[face.mIndices[0]], local[face.mIndices[1]], local[face.mIndices[2]]};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // a degenerate sliver has no area
      out.triangles.push_back(t);
    }
  }
  if (out.triangles.empty()) fail("holds no triangles");
  // Watertight: every undirected edge on exactly two triangles.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : out.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  std::size_t open = 0;
  for (const auto& [edge, count] : edges) open += count != 2 ? 1 : 0;
  if (open > 0)
    fail("is not watertight (" + std::to_string(open) + " of " + std::to_string(edges.size()) +
         " edges are not shared by exactly two triangles)");
}

}  // namespace

void registerMeshGeometry(GeometryRegistry& registry) {
  GeometryInfo info{
      "mesh",
      "a closed triangle mesh from an STL, OBJ or PLY file, scaled and placed by a pose",
      {build::key("file", ParamKind::kText, "", "", "the mesh file (.stl, .obj, .ply), relative to the scenario"),
       [] {
         core::ParamSpec p = build::key("units", ParamKind::kEnum, "m", "", "the unit of the file's coordinates");
         p.choices = {"m", "cm", "mm", "in", "ft"};
         return p;
       }(),
       build::realKey("scale", "1", 0.0, build::kInf, "", "a factor on the coordinates (after the unit)", true),
       build::key("position", ParamKind::kList, "[0, 0, 0]", "m", "[x, y, z]: where the file's origin goes"),
       build::key("rpy", ParamKind::kList, "[0, 0, 0]", "rad",
                  "[roll, pitch, yaw]: rotation about the file's origin (x, then y, then z, fixed axes)")},
      [](const EntryReader& entry, std::vector<Obstacle>& out) {
        const std::string file = entry.resolve(entry.text("file"));
        std::string units = "m";
        if (entry.has("units")) {
          units = entry.text("units");
          if (units != "m" && units != "cm" && units != "mm" && units != "in" && units != "ft")
            entry.fail("units", "unknown units '" + units + "'", "one of m, cm, mm, in, ft");
        }
        const double scale = entry.number("scale", 1.0);
        if (!(scale > 0.0)) entry.fail("scale", "scale " + entry.scalar("scale").value_or("") + " is not positive", "a number > 0");
        Solid s;
        s.kind = Solid::Kind::kMesh;
        s.pose = build::readPose(entry, "position");
        core::checkInputFile(file, "the mesh file", kMaxMeshFileBytes);
        const auto fail = [&](const std::string& problem) {
          throw core::InputError(file, 0,
                                 "the mesh " + problem + " (referenced from " + entry.source().file + ":" +
                                     std::to_string(entry.line("file")) + ")",
                                 "a closed triangle mesh in STL, OBJ or PLY");
        };
        readMesh(file, unitScale(units) * scale, s, fail);
        build::pushSolid(std::move(s), out);
      },
      GeometryDimensions::kSolid};
  registry.add(std::move(info));
}

}  // namespace swarmform::collision
