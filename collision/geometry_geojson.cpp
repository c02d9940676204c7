// geojson: obstacles from a GeoJSON FeatureCollection. Coordinates are read as planar metres (x, y);
// no map projection is applied. Polygon / MultiPolygon (holes allowed), LineString with a `width`
// property (a thick wall), Point with a `radius` property (default 0). One obstacle per feature.
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "collision/builder_util.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/json_errors.h"
#include "collision/geometry_registry.h"

namespace swarmform::collision {

using core::InputError;
using core::Vec2;

namespace {

using nlohmann::json;

// Whether object `j` has `key` equal to the string `value`. (json::value(key, "") would throw
// type_error for a non-string member, past the feature's error handling.)
bool isString(const json& j, const char* key, const char* value) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() && it->get_ref<const std::string&>() == value;
}

struct FeatureError : std::runtime_error {
  FeatureError(const std::string& problem, const std::string& expected)
      : std::runtime_error(problem), expected(expected) {}
  std::string expected;
};

Vec2 position(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() < 2 || !j[0].is_number() || !j[1].is_number())
    throw FeatureError(what + " is not a position", "[x, y] numbers");
  const Vec2 v{j[0].get<double>(), j[1].get<double>()};
  if (!std::isfinite(v.x) || !std::isfinite(v.y)) throw FeatureError(what + " is not finite", "finite numbers");
  return v;
}

std::vector<Vec2> ring(const json& j, const std::string& what) {
  if (!j.is_array()) throw FeatureError(what + " is not an array of positions", "[[x, y], ...]");
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < j.size(); ++i) pts.push_back(position(j[i], what + "[" + std::to_string(i) + "]"));
  return pts;
}

void addPolygon(const json& coords, const std::string& what, Obstacle& ob) {
  if (!coords.is_array() || coords.empty()) throw FeatureError(what + " has no rings", "[[outer ring], [hole], ...]");
  const std::vector<Vec2> outer = ring(coords[0], what + "[0]");
  std::vector<std::vector<Vec2>> holes;
  for (std::size_t i = 1; i < coords.size(); ++i)
    holes.push_back(ring(coords[i], what + "[" + std::to_string(i) + "]"));
  std::vector<ConvexPolygon> pieces;
  try {
    pieces = build::decomposePolygon(outer, holes);
  } catch (const std::invalid_argument& e) {
    throw FeatureError(what + ": " + e.what(), "a simple polygon with >= 3 vertices and non-zero area");
  }
  for (auto& p : pieces) ob.convex_pieces.push_back(std::move(p));
  ob.outline.push_back(outer);
  for (auto& h : holes) ob.outline.push_back(std::move(h));
}

double property(const json& feature, const char* key, bool required, double fallback) {
  const json* props =
      feature.contains("properties") && feature["properties"].is_object() ? &feature["properties"] : nullptr;
  if (!props || !props->contains(key)) {
    if (required) throw FeatureError(std::string("missing property '") + key + "'", std::string(key) + ": a number");
    return fallback;
  }
  const json& v = (*props)[key];
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw FeatureError(std::string("property '") + key + "' is not a number", "a finite number");
  return v.get<double>();
}

Obstacle featureObstacle(const json& f) {
  if (!f.is_object() || !isString(f, "type", "Feature"))
    throw FeatureError("is not a Feature object", "{\"type\": \"Feature\", \"geometry\": ...}");
  if (!f.contains("geometry") || !f["geometry"].is_object())
    throw FeatureError("has no geometry object", "a geometry: Polygon, MultiPolygon, LineString or Point");
  const json& g = f["geometry"];
  const std::string type = g.contains("type") && g["type"].is_string() ? g["type"].get<std::string>() : "";
  if (!g.contains("coordinates")) throw FeatureError("geometry has no coordinates", "\"coordinates\": [...]");
  const json& c = g["coordinates"];
  Obstacle ob;
  if (type == "Polygon") {
    addPolygon(c, "coordinates", ob);
  } else if (type == "MultiPolygon") {
    if (!c.is_array() || c.empty()) throw FeatureError("MultiPolygon has no polygons", "[[[ring], ...], ...]");
    for (std::size_t i = 0; i < c.size(); ++i) addPolygon(c[i], "coordinates[" + std::to_string(i) + "]", ob);
  } else if (type == "LineString") {
    const double w = property(f, "width", true, 0.0);
    try {
      build::thickPolyline(ring(c, "coordinates"), w, ob);
    } catch (const std::invalid_argument& e) {
      throw FeatureError(std::string("LineString: ") + e.what(), ">= 2 distinct positions and a width > 0");
    }
  } else if (type == "Point") {
    const double r = property(f, "radius", false, 0.0);
    if (r < 0.0) throw FeatureError("radius " + std::to_string(r) + " is negative", "a radius >= 0");
    ob.circles.push_back({position(c, "coordinates"), r});
  } else {
    throw FeatureError("geometry type '" + type + "' is not supported",
                       "Polygon, MultiPolygon, LineString (with a width property) or Point (with a radius property)");
  }
  return ob;
}

std::string featureLabel(const json& f, std::size_t index) {
  std::string label = "features[" + std::to_string(index) + "]";
  if (f.is_object() && f.contains("id")) {
    const json& id = f["id"];
    // A structured id is named by its type: dumping it would recurse once per nesting level.
    label += " (id " +
             (id.is_string()      ? "'" + id.get<std::string>() + "'"
              : id.is_primitive() ? id.dump()
                                  : std::string(id.type_name())) +
             ")";
  } else if (f.is_object() && f.contains("properties") && f["properties"].is_object() &&
             f["properties"].contains("name") && f["properties"]["name"].is_string()) {
    label += " (name '" + f["properties"]["name"].get<std::string>() + "')";
  }
  return label;
}

}  // namespace

void registerGeojsonGeometry(GeometryRegistry& registry) {
  registry.add({"geojson",
                "obstacles from a GeoJSON FeatureCollection (planar x, y in metres)",
                {build::key("file", core::ParamKind::kText, "", "",
                            "x.geojson: Polygon, MultiPolygon, LineString + width property, Point + radius property")},
                [](const EntryReader& entry, std::vector<Obstacle>& out) {
                  const GeometrySource& src = entry.source();
                  const std::string path = entry.resolve(entry.text("file"));
                  const std::string from = " (referenced from " + src.file + ":" + std::to_string(entry.line()) + ")";
                  core::checkInputFile(path, "the GeoJSON file", core::kMaxDataFileBytes);
                  std::ifstream in(path);
                  if (!in) throw InputError(path, 0, "cannot open the GeoJSON file" + from);
                  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
                  json doc;
                  try {
                    doc = json::parse(text);
                  } catch (const json::parse_error& e) {
                    throw InputError(path, 0, "not valid JSON at byte " + std::to_string(e.byte) + from);
                  } catch (const json::exception& e) {  // out_of_range.406: a number too large for a double
                    throw core::jsonInputError(path, text, e, from);
                  }
                  if (!doc.is_object() || !isString(doc, "type", "FeatureCollection") || !doc.contains("features") ||
                      !doc["features"].is_array())
                    throw InputError(path, 0, "not a GeoJSON FeatureCollection" + from,
                                     "{\"type\": \"FeatureCollection\", \"features\": [...]}");
                  const json& features = doc["features"];
                  for (std::size_t i = 0; i < features.size(); ++i) {
                    const std::string label = featureLabel(features[i], i);
                    try {
                      Obstacle ob = featureObstacle(features[i]);
                      ob.type = "geojson";
                      ob.name = (src.name.empty() ? std::string("geojson") : src.name) + "/" + label;
                      out.push_back(std::move(ob));
                    } catch (const FeatureError& e) {
                      throw InputError(path, 0, label + ": " + e.what(), e.expected);
                    } catch (const json::exception& e) {
                      throw InputError(path, 0, label + ": " + core::jsonErrorText(e));
                    }
                  }
                }});
}

}  // namespace swarmform::collision
