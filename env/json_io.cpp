// JSON instances: {"name": "...", "waypoints": [[x, y], ...], "starts": [[x, y], ...]?}.
#include <nlohmann/json.hpp>

#include "env/atomic_file.hpp"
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
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      std::string shown = p.dump();
      if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
      text::fail(source, 0, key + "[" + std::to_string(i) + "] is not an array of 2 numbers: " + shown);
    }
    points.row(static_cast<Eigen::Index>(i)) << p[0].get<double>(), p[1].get<double>();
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

nlohmann::json parse_json_file(const std::filesystem::path& path) {
  const std::string content = text::read_file(path);
  try {
    return json::parse(content);
  } catch (const json::exception& e) {
    // Drop nlohmann's "[json.exception.parse_error.101] " tag; keep its line, column or bad number.
    const std::string what = e.what();
    const auto tag_end = what.find("] ");
    text::fail(path.string(), 0, "invalid JSON: " + (tag_end == std::string::npos ? what : what.substr(tag_end + 2)));
  }
}

Instance load_json(const std::filesystem::path& path) {
  const std::string source = path.string();
  const json document = parse_json_file(path);
  if (!document.is_object())
    text::fail(source, 0, "expected an object {\"name\", \"waypoints\", \"starts\"}, got " +
                              std::string(document.type_name()));
  // Unknown keys are refused so that a misspelt "starts" is not silently dropped.
  for (const auto& [key, value] : document.items())
    if (key != "name" && key != "waypoints" && key != "starts")
      text::fail(source, 0, "unknown key \"" + key + "\" (known: name, waypoints, starts)");

  Instance instance;
  if (document.contains("name") && !document["name"].is_string())
    text::fail(source, 0, "\"name\" must be a string");
  instance.name = document.value("name", "");
  if (instance.name.empty()) instance.name = path.stem().string();
  if (!document.contains("waypoints")) text::fail(source, 0, "missing \"waypoints\"");
  instance.waypoints = points_from_json(document["waypoints"], "waypoints", source);
  if (document.contains("starts")) instance.starts = points_from_json(document["starts"], "starts", source);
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
  std::string out = "{\n  \"name\": " + json(instance.name).dump(-1, ' ', false, json::error_handler_t::replace) +
                    ",\n  \"waypoints\": " + points_text(instance.waypoints);
  if (instance.starts.rows() > 0) out += ",\n  \"starts\": " + points_text(instance.starts);
  out += "\n}\n";
  write_file_atomically(path, out);
}

}  // namespace mrta
