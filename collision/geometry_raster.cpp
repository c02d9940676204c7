// Obstacles from raster maps: occupancy_image (an image + ROS map_server parameters inline), ros_map
// (a ROS map_server YAML file) and movingai_map (a MovingAI benchmark .map). Occupied pixels are merged
// into rectangles (greedy maximal), one obstacle per 8-connected blob.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "collision/builder_util.h"
#include "core/error.h"
#include "core/yaml_errors.h"
#include "collision/geometry_registry.h"

namespace swarmform::collision {

using core::InputError;
using core::Vec2;

namespace {

struct MapParams {
  std::string image;  // resolved path
  double resolution = 0.0;
  Vec2 origin;
  double yaw = 0.0;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  bool negate = false;
  bool unknown_occupied = false;
};

// Reads the map_server keys of `node`; the image path resolves against `src.base_dir`.
MapParams readParams(const YAML::Node& node, const GeometrySource& src, const char* image_key) {
  MapParams p;
  p.image = build::resolve(src, build::string(node, image_key, src));
  p.resolution = build::number(node, "resolution", src);
  if (!(p.resolution > 0.0)) build::fail(node["resolution"], src, "resolution must be > 0", "metres per pixel > 0");
  if (build::has(node, "origin")) {
    const YAML::Node o = node["origin"];
    if (!o.IsSequence() || (o.size() != 2 && o.size() != 3))
      build::fail(o, src, "'origin' is not [x, y] or [x, y, yaw]", "origin: [x, y, yaw]");
    std::vector<double> v;
    for (std::size_t i = 0; i < o.size(); ++i)
      v.push_back(build::numberValue(o[i], "origin[" + std::to_string(i) + "]", src));
    p.origin = {v[0], v[1]};
    if (v.size() == 3) p.yaw = v[2];
  }
  p.occupied_thresh = build::number(node, "occupied_thresh", src, 0.65);
  p.free_thresh = build::number(node, "free_thresh", src, 0.196);
  if (p.occupied_thresh < 0.0 || p.occupied_thresh > 1.0 || p.free_thresh < 0.0 || p.free_thresh > p.occupied_thresh)
    build::fail(node, src, "thresholds out of order", "0 <= free_thresh <= occupied_thresh <= 1");
  p.negate = build::boolean(node, "negate", src, false);
  p.unknown_occupied = build::boolean(node, "unknown_occupied", src, false);
  return p;
}

void buildFromParams(const YAML::Node& node, const GeometrySource& src, const MapParams& p, const std::string& type,
                     std::vector<Obstacle>& out) {
  build::GrayImage img;
  try {
    img = build::readGrayImage(p.image);
  } catch (const std::runtime_error& e) {
    throw InputError(
        p.image, 0,
        std::string(e.what()) + " (referenced from " + src.file + ":" + std::to_string(build::lineOf(node)) + ")",
        "a readable P2/P5 PGM or PNG image");
  }
  std::vector<std::uint8_t> occ(img.pixels.size());
  for (std::size_t i = 0; i < occ.size(); ++i) {
    // ROS map_server: p = (255 - value) / 255 (value / 255 when negated); occupied when p > occupied_thresh.
    const double v = img.pixels[i];
    const double prob = p.negate ? v / 255.0 : (255.0 - v) / 255.0;
    occ[i] = prob > p.occupied_thresh || (p.unknown_occupied && prob >= p.free_thresh);
  }
  build::rasterObstacles(occ, img.width, img.height, p.resolution, p.origin, p.yaw, type,
                         src.name.empty() ? type : src.name, out);
}

}  // namespace

void registerOccupancyImageGeometry(GeometryRegistry& registry) {
  registry.add({"occupancy_image", "an occupancy-grid image (PGM/PNG) in the ROS map_server convention",
                "image: file, resolution: m/pixel, origin: [x, y, yaw] (lower-left pixel), occupied_thresh (0.65), "
                "free_thresh (0.196), negate (false), unknown_occupied (false)",
                [](const YAML::Node& node, const GeometrySource& src, std::vector<Obstacle>& out) {
                  build::checkKeys(node, src,
                                   {"image", "resolution", "origin", "occupied_thresh", "free_thresh", "negate",
                                    "unknown_occupied", "mode"});
                  buildFromParams(node, src, readParams(node, src, "image"), "occupancy_image", out);
                }});
}

void registerRosMapGeometry(GeometryRegistry& registry) {
  registry.add({"ros_map", "a ROS map_server map: a YAML file naming an image and its parameters",
                "file: map.yaml (its keys: image, resolution, origin, occupied_thresh, free_thresh, negate)",
                [](const YAML::Node& node, const GeometrySource& src, std::vector<Obstacle>& out) {
                  build::checkKeys(node, src, {"file", "unknown_occupied"});
                  const std::string path = build::resolve(src, build::string(node, "file", src));
                  YAML::Node map;
                  try {
                    map = YAML::LoadFile(path);
                  } catch (const YAML::BadFile&) {
                    throw InputError(path, 0,
                                     "cannot open the ROS map file (referenced from " + src.file + ":" +
                                         std::to_string(build::lineOf(node)) + ")");
                  } catch (const YAML::Exception& e) {
                    throw InputError(path, e.mark.line + 1, "YAML syntax error: " + core::yamlMessage(e));
                  }
                  GeometrySource inner{path, std::filesystem::path(path).parent_path().string(), src.name};
                  build::checkKeys(
                      map, inner,
                      {"image", "resolution", "origin", "occupied_thresh", "free_thresh", "negate", "mode"});
                  MapParams p = readParams(map, inner, "image");
                  p.unknown_occupied = build::boolean(node, "unknown_occupied", src, false);
                  buildFromParams(map, inner, p, "ros_map", out);
                }});
}

void registerMovingAiMapGeometry(GeometryRegistry& registry) {
  registry.add(
      {"movingai_map", "a MovingAI benchmark grid map (.map, type octile); '@OTW' blocked, '.GS' free",
       "file: x.map, resolution: m/cell (default 1), origin: [x, y] (default [0, 0])",
       [](const YAML::Node& node, const GeometrySource& src, std::vector<Obstacle>& out) {
         build::checkKeys(node, src, {"file", "resolution", "origin"});
         const std::string path = build::resolve(src, build::string(node, "file", src));
         const double res = build::number(node, "resolution", src, 1.0);
         if (!(res > 0.0)) build::fail(node["resolution"], src, "resolution must be > 0", "metres per cell > 0");
         const Vec2 origin = build::has(node, "origin") ? build::vec2(node, "origin", src) : Vec2{};
         std::ifstream in(path);
         if (!in)
           throw InputError(path, 0,
                            "cannot open the MovingAI map (referenced from " + src.file + ":" +
                                std::to_string(build::lineOf(node)) + ")");
         int line_no = 0;
         std::string line;
         auto header = [&](const std::string& key) -> std::string {
           if (!std::getline(in, line)) throw InputError(path, line_no + 1, "file ends inside the header", key);
           ++line_no;
           if (!line.empty() && line.back() == '\r') line.pop_back();
           std::istringstream ls(line);
           std::string k, v;
           ls >> k >> v;
           if (k != key.substr(0, key.find(' ')))
             throw InputError(path, line_no, "header line '" + line + "'", "'" + key + "'");
           return v;
         };
         const std::string type = header("type octile");
         if (type != "octile") throw InputError(path, line_no, "map type '" + type + "'", "'type octile'");
         auto dim = [&](const char* key) {
           const std::string v = header(std::string(key) + " N");
           int n = 0;
           try {
             std::size_t used = 0;
             n = std::stoi(v, &used);
             if (used != v.size()) n = 0;
           } catch (const std::exception&) {
           }
           if (n <= 0 || n > build::kMaxImageSide)
             throw InputError(path, line_no, std::string(key) + " '" + v + "'",
                              "an integer in 1.." + std::to_string(build::kMaxImageSide));
           return n;
         };
         const int h = dim("height");
         const int w = dim("width");
         header("map");
         std::vector<std::uint8_t> occ(static_cast<std::size_t>(w) * h);
         for (int r = 0; r < h; ++r) {
           if (!std::getline(in, line))
             throw InputError(path, line_no + 1, "map has " + std::to_string(r) + " rows", std::to_string(h) + " rows");
           ++line_no;
           if (!line.empty() && line.back() == '\r') line.pop_back();
           if (static_cast<int>(line.size()) != w)
             throw InputError(path, line_no, "row has " + std::to_string(line.size()) + " cells",
                              std::to_string(w) + " cells");
           for (int c = 0; c < w; ++c) {
             const char ch = line[static_cast<std::size_t>(c)];
             if (ch == '.' || ch == 'G' || ch == 'S') continue;
             if (ch == '@' || ch == 'O' || ch == 'T' || ch == 'W') {
               occ[static_cast<std::size_t>(r) * w + c] = 1;
               continue;
             }
             throw InputError(path, line_no,
                              "unknown terrain '" + std::string(1, ch) + "' in column " + std::to_string(c + 1),
                              "one of . G S (free) @ O T W (blocked)");
           }
         }
         build::rasterObstacles(occ, w, h, res, origin, 0.0, "movingai_map",
                                src.name.empty() ? std::string("movingai_map") : src.name, out);
       }});
}

}  // namespace swarmform::collision
