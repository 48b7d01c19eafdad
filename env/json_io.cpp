// JSON instances: {"name": "...", "waypoints": [[x, y], ...], "starts": [[x, y], ...]?,
// "edge_weight_type": "GEO"?} (the TSPLIB type, written when it is not EUC_2D).
#include <nlohmann/json.hpp>

#include "env/atomic_file.hpp"
#include "env/coordinates.hpp"
#include "env/json_file.hpp"
#include "env/load_points.hpp"
#include "env/loaders.hpp"
#include "env/text_parse.hpp"

namespace mrta {

namespace {
using nlohmann::json;

// `value` as P×2 points; `key` names it in messages ("waypoints[3] ...").
Points points_from_json(const json& value, const std::string& key, const std::string& source) {
  if (!value.is_array()) text::fail(source, 0, "\"" + key + "\" must be an array of [x, y] pairs");
  Points points(static_cast<Eigen::Index>(value.size()), 2);
  for (std::size_t i = 0; i < value.size(); ++i) {
    const json& p = value[i];
    const std::string name = key + "[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      text::fail(source, 0, name + " is not an array of 2 numbers: " + json_excerpt(p));
    for (int c = 0; c < 2; ++c) {
      const double v = p[static_cast<std::size_t>(c)].get<double>();
      check_coordinate(v, source, 0, name + (c ? " y" : " x"));
      points(static_cast<Eigen::Index>(i), c) = v;
    }
  }
  return points;
}

// A JSON array of P×2 points, each number in its shortest round-trip form.
std::string points_text(const Points& points) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    out += std::string(i ? ",\n" : "\n") + "    [" + json(points(i, 0)).dump() + ", " + json(points(i, 1)).dump() + "]";
  return out + "\n  ]";
}
}  // namespace

Instance load_json(const std::filesystem::path& path) {
  const std::string source = path.string();
  const json document = parse_json_file(path);
  if (!document.is_object())
    text::fail(source, 0, "expected an object {\"name\", \"waypoints\", \"starts\"}, got " +
                              std::string(document.type_name()));
  // Unknown keys are refused so that a misspelt "starts" is not silently dropped.
  for (const auto& [key, value] : document.items())
    if (key != "name" && key != "waypoints" && key != "starts" && key != "edge_weight_type")
      text::fail(source, 0, "unknown key " + json_excerpt(key) + " (known: name, waypoints, starts, edge_weight_type)");

  Instance instance;
  if (document.contains("name") && !document["name"].is_string())
    text::fail(source, 0, "\"name\" must be a string");
  instance.name = text::require_name(document.value("name", ""), source, 0, "\"name\"");
  if (instance.name.empty()) instance.name = path.stem().string();
  if (!document.contains("waypoints")) text::fail(source, 0, "missing \"waypoints\"");
  instance.waypoints = points_from_json(document["waypoints"], "waypoints", source);
  if (document.contains("starts")) instance.starts = points_from_json(document["starts"], "starts", source);
  if (document.contains("edge_weight_type")) {
    const json& type = document["edge_weight_type"];
    const auto named = type.is_string() ? edge_weight_type_named(type.get<std::string>()) : std::nullopt;
    if (!named)
      text::fail(source, 0, "\"edge_weight_type\" is " + json_excerpt(type) + " (known: EUC_2D, CEIL_2D, ATT, GEO)");
    instance.edge_weight = *named;
  }
  validate(instance, source);
  return instance;
}

Points load_json_starts(const std::filesystem::path& path) {
  const std::string source = path.string();
  const json document = parse_json_file(path);
  if (document.is_array()) return points_from_json(document, "starts", source);
  if (document.is_object() && document.contains("starts")) return points_from_json(document["starts"], "starts", source);
  text::fail(source, 0, "expected a list [[x, y], ...] or an object with \"starts\"");
}

void save_json(const Instance& instance, const std::filesystem::path& path) {
  validate(instance, path.string());  // NaN would be written as null and never load again
  // Invalid UTF-8 in a name (a Latin-1 TSPLIB NAME) is replaced rather than refused.
  std::string out = "{\n  \"name\": " + dump_json(instance.name) + ",\n  \"waypoints\": " + points_text(instance.waypoints);
  if (instance.starts.rows() > 0) out += ",\n  \"starts\": " + points_text(instance.starts);
  if (instance.edge_weight != EdgeWeightType::euc_2d)
    out += ",\n  \"edge_weight_type\": " + json(std::string(to_string(instance.edge_weight))).dump();
  out += "\n}\n";
  write_file_atomically(path, out);
}

}  // namespace mrta
