// Obstacles from raster maps: occupancy_image (an image + ROS map_server parameters inline), ros_map
// (a ROS map_server YAML file) and movingai_map (a MovingAI benchmark .map). Occupied pixels are merged
// into rectangles (greedy maximal), one obstacle per 8-connected blob.
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "collision/builder_util.h"
#include "core/error.h"
#include "core/input_file.h"
#include "collision/geometry_registry.h"
#include "core/error.h"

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

// Reads the map_server keys of `entry`; the image path resolves against the entry's base_dir.
MapParams readParams(const EntryReader& entry, const char* image_key) {
  MapParams p;
  p.image = entry.resolve(entry.text(image_key));
  p.resolution = entry.number("resolution");
  if (!(p.resolution > 0.0)) entry.fail("resolution", "resolution must be > 0", "metres per pixel > 0");
  if (entry.has("origin")) {
    const long n = entry.listSize("origin");
    if (n != 2 && n != 3) entry.fail("origin", "'origin' is not [x, y] or [x, y, yaw]", "origin: [x, y, yaw]");
    std::vector<double> v;
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
      v.push_back(entry.numberAt("origin", i, "origin[" + std::to_string(i) + "]"));
    p.origin = {v[0], v[1]};
    if (v.size() == 3) p.yaw = v[2];
  }
  p.occupied_thresh = entry.number("occupied_thresh", 0.65);
  p.free_thresh = entry.number("free_thresh", 0.196);
  if (p.occupied_thresh < 0.0 || p.occupied_thresh > 1.0 || p.free_thresh < 0.0 || p.free_thresh > p.occupied_thresh)
    entry.fail("", "thresholds out of order", "0 <= free_thresh <= occupied_thresh <= 1");
  p.negate = entry.boolean("negate", false);
  p.unknown_occupied = entry.boolean("unknown_occupied", false);
  return p;
}

// The map_server keys, shared by occupancy_image (inline) and the file a ros_map names.
std::vector<core::ParamSpec> mapServerKeys(const char* image_doc) {
  using core::ParamKind;
  return {
      build::key("image", ParamKind::kText, "", "", image_doc),
      build::realKey("resolution", "", 0.0, build::kInf, "m/pixel", "pixel side", /*lo_exclusive=*/true),
      build::key("origin", ParamKind::kList, "[0, 0, 0]", "m, m, rad",
                 "[x, y] or [x, y, yaw]: pose of the lower-left pixel's lower-left corner"),
      build::realKey("occupied_thresh", "0.65", 0.0, 1.0, "",
                     "a pixel is occupied when its occupancy p exceeds this (p = (255 - v) / 255)"),
      build::realKey("free_thresh", "0.196", 0.0, 1.0, "",
                     "below this a pixel is free; between the two it is unknown (<= occupied_thresh)"),
      build::key("negate", ParamKind::kBool, "false", "", "p = v / 255 instead (0/1 accepted)"),
  };
}

void buildFromParams(const EntryReader& entry, const MapParams& p, const std::string& type,
                     std::vector<Obstacle>& out) {
  const GeometrySource& src = entry.source();
  build::GrayImage img;
  try {
    img = build::readGrayImage(p.image);
  } catch (const std::runtime_error& e) {
    throw InputError(p.image, 0,
                     std::string(e.what()) + " (referenced from " + src.file + ":" + std::to_string(entry.line()) + ")",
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
  using core::ParamKind;
  std::vector<core::ParamSpec> keys = mapServerKeys("the image file (PGM/PNG)");
  keys.push_back(build::key("unknown_occupied", ParamKind::kBool, "false", "", "unknown pixels count as occupied"));
  keys.push_back(
      build::key("mode", ParamKind::kText, "trinary", "", "map_server's mode; accepted and ignored (trinary reading)"));
  registry.add({"occupancy_image", "an occupancy-grid image (PGM/PNG) in the ROS map_server convention", keys,
                [](const EntryReader& entry, std::vector<Obstacle>& out) {
                  buildFromParams(entry, readParams(entry, "image"), "occupancy_image", out);
                }});
}

void registerRosMapGeometry(GeometryRegistry& registry) {
  using core::ParamKind;
  registry.add({"ros_map",
                "a ROS map_server map: a YAML file naming an image and its parameters",
                {build::key("file", ParamKind::kText, "", "",
                            "map.yaml (its keys: image, resolution, origin, occupied_thresh, free_thresh, negate)"),
                 build::key("unknown_occupied", ParamKind::kBool, "false", "", "unknown pixels count as occupied")},
                [](const EntryReader& entry, std::vector<Obstacle>& out) {
                  const std::string path = entry.resolve(entry.text("file"));
                  const std::unique_ptr<EntryReader> map = entry.openFile(path, "ROS map file");
                  std::vector<std::string> map_keys;
                  for (const core::ParamSpec& k : mapServerKeys("")) map_keys.push_back(k.name);
                  map_keys.push_back("mode");
                  map->checkKeys(map_keys);
                  MapParams p = readParams(*map, "image");
                  p.unknown_occupied = entry.boolean("unknown_occupied", false);
                  buildFromParams(*map, p, "ros_map", out);
                }});
}

void registerMovingAiMapGeometry(GeometryRegistry& registry) {
  registry.add(
      {"movingai_map",
       "a MovingAI benchmark grid map (.map, type octile); '@OTW' blocked, '.GS' free",
       {build::key("file", core::ParamKind::kText, "", "", "x.map"),
        build::realKey("resolution", "1", 0.0, build::kInf, "m/cell", "cell side", /*lo_exclusive=*/true),
        build::key("origin", core::ParamKind::kPoint, "[0, 0]", "m", "position of the lower-left cell's corner")},
       [](const EntryReader& entry, std::vector<Obstacle>& out) {
         const GeometrySource& src = entry.source();
         const std::string path = entry.resolve(entry.text("file"));
         const double res = entry.number("resolution", 1.0);
         if (!(res > 0.0)) entry.fail("resolution", "resolution must be > 0", "metres per cell > 0");
         const Vec2 origin = entry.has("origin") ? entry.point("origin") : Vec2{};
         core::checkInputFile(path, "the MovingAI map", core::kMaxDataFileBytes);
         std::ifstream in(path);
         if (!in)
           throw InputError(
               path, 0,
               "cannot open the MovingAI map (referenced from " + src.file + ":" + std::to_string(entry.line()) + ")");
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
