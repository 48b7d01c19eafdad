#include "env/rollout/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "env/error.hpp"
#include "env/json_file.hpp"
#include "env/text_parse.hpp"

namespace mrta::rollout {

namespace {
using nlohmann::json;
constexpr double degrees = std::numbers::pi / 180.0;

// One JSON object being read: every message names the file and the field's path.
struct Reader {
  const std::string& source;
  const json& value;
  std::string path;  // "obstacles[2]", "" for the document

  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(source + ": " + (path.empty() ? "" : path + ": ") + problem);
  }
  std::string name(const char* key) const { return path.empty() ? key : path + "." + key; }

  // Refuses unknown keys, so a misspelt optional field is not silently dropped.
  void only(std::initializer_list<const char*> keys) const {
    if (!value.is_object()) fail(std::string("expected an object, got ") + value.type_name());
    for (const auto& item : value.items()) {
      const std::string& key = item.key();
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; })) {
        std::string known;
        for (const char* k : keys) known += std::string(known.empty() ? "" : ", ") + k;
        fail(fmt::format("unknown field \"{}\" (known: {})", key, known));
      }
    }
  }
  bool has(const char* key) const { return value.contains(key); }
  const json& need(const char* key) const {
    if (!value.contains(key)) fail(fmt::format("missing \"{}\"", key));
    return value[key];
  }
  Reader child(const char* key) const { return {source, need(key), name(key)}; }
  // Every number of a scenario: finite and within ±max_scenario_number (Box2D computes in float).
  double number(const char* key) const {
    const json& v = need(key);
    if (!v.is_number()) fail(fmt::format("\"{}\" must be a number, got {}", key, json_excerpt(v)));
    return checked(key, v.get<double>());
  }
  double checked(const char* key, double x) const {
    if (!std::isfinite(x)) fail(fmt::format("\"{}\" is not finite", key));
    if (std::abs(x) > max_scenario_number)
      fail(fmt::format("\"{}\" is {:g}, outside ±{:g}", key, x, max_scenario_number));
    return x;
  }
  // An angle in degrees (any finite size within range), in radians reduced to [-π, π].
  double angle_or(const char* key, double fallback_deg) const {
    return std::remainder(has(key) ? number(key) : fallback_deg, 360.0) * degrees;
  }
  double positive(const char* key) const {
    const double x = number(key);
    if (x <= 0.0) fail(fmt::format("\"{}\" must be positive, got {}", key, x));
    return x;
  }
  double positive_or(const char* key, double fallback) const { return has(key) ? positive(key) : fallback; }
  std::pair<double, double> pair(const char* key) const {
    const json& v = need(key);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      fail(fmt::format("\"{}\" must be an array of 2 numbers, got {}", key, json_excerpt(v)));
    return {checked(key, v[0].get<double>()), checked(key, v[1].get<double>())};
  }
  const json& array(const char* key) const {
    const json& v = need(key);
    if (!v.is_array()) fail(fmt::format("\"{}\" must be an array", key));
    return v;
  }
};

Obstacle parse_obstacle(const Reader& r) {
  if (!r.value.is_object()) r.fail(std::string("expected an object, got ") + r.value.type_name());
  const json& type = r.need("type");
  if (!type.is_string()) r.fail("\"type\" must be a string");
  Obstacle o;
  const auto [x, y] = r.pair("center");
  o.x = x;
  o.y = y;
  if (type == "rectangle") {
    r.only({"type", "center", "size", "angle_deg"});
    const auto [w, h] = r.pair("size");
    if (w <= 0.0 || h <= 0.0) r.fail(fmt::format("\"size\" must be positive, got [{}, {}]", w, h));
    o.shape = Obstacle::Shape::rectangle;
    o.width = w;
    o.height = h;
    o.angle = r.angle_or("angle_deg", 0.0);
  } else if (type == "circle") {
    r.only({"type", "center", "radius"});
    o.shape = Obstacle::Shape::circle;
    o.radius = r.positive("radius");
  } else {
    r.fail(fmt::format("unknown obstacle type {} (known: rectangle, circle)", json_excerpt(type)));
  }
  return o;
}

// A point must lie in the workspace and outside every obstacle.
void check_free(const Scenario& s, const Reader& r, double x, double y) {
  if (x < 0.0 || y < 0.0 || x > s.width || y > s.height)
    r.fail(fmt::format("({}, {}) is outside the {} x {} m workspace", x, y, s.width, s.height));
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    if (s.obstacles[i].signed_distance(x, y) <= 0.0)
      r.fail(fmt::format("({}, {}) is inside obstacles[{}]", x, y, i));
}
}  // namespace

double Obstacle::signed_distance(double px, double py) const {
  const double dx = px - x, dy = py - y;
  if (shape == Shape::circle) return std::hypot(dx, dy) - radius;
  // Into the rectangle's own frame, then the box distance.
  const double c = std::cos(angle), s = std::sin(angle);
  const double lx = std::abs(c * dx + s * dy) - 0.5 * width;
  const double ly = std::abs(-s * dx + c * dy) - 0.5 * height;
  const double outside = std::hypot(std::max(lx, 0.0), std::max(ly, 0.0));
  return outside + std::min(std::max(lx, ly), 0.0);
}

double Scenario::clearance(double px, double py) const {
  double d = std::min({px, py, width - px, height - py});
  for (const auto& o : obstacles) d = std::min(d, o.signed_distance(px, py));
  return d;
}

Scenario parse_scenario(const json& document, const std::string& source) {
  const Reader top{source, document, ""};
  top.only({"name", "note", "workspace", "robot", "obstacles", "robots", "waypoints"});
  Scenario s;
  if (top.has("name")) {
    if (!document["name"].is_string()) top.fail("\"name\" must be a string");
    s.name = text::require_name(document["name"].get<std::string>(), source, 0, "\"name\"");
  } else {
    s.name = std::filesystem::path(source).stem().string();
  }
  if (top.has("note") && !document["note"].is_string()) top.fail("\"note\" must be a string");

  const Reader ws = top.child("workspace");
  ws.only({"width", "height"});
  s.width = ws.positive("width");
  s.height = ws.positive("height");

  if (top.has("robot")) {
    const Reader rm = top.child("robot");
    rm.only({"radius", "max_linear_speed", "max_angular_speed", "max_linear_accel", "max_angular_accel"});
    s.robot.radius = rm.positive_or("radius", s.robot.radius);
    s.robot.max_linear_speed = rm.positive_or("max_linear_speed", s.robot.max_linear_speed);
    s.robot.max_angular_speed = rm.positive_or("max_angular_speed", s.robot.max_angular_speed);
    s.robot.max_linear_accel = rm.positive_or("max_linear_accel", s.robot.max_linear_accel);
    s.robot.max_angular_accel = rm.positive_or("max_angular_accel", s.robot.max_angular_accel);
  }

  if (top.has("obstacles")) {
    const json& list = top.array("obstacles");
    for (std::size_t i = 0; i < list.size(); ++i)
      s.obstacles.push_back(parse_obstacle({source, list[i], fmt::format("obstacles[{}]", i)}));
  }

  const json& robots = top.array("robots");
  if (robots.empty()) top.fail("\"robots\" is empty: give at least one start pose");
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Reader r{source, robots[i], fmt::format("robots[{}]", i)};
    r.only({"x", "y", "yaw_deg"});
    Pose p{r.number("x"), r.number("y"), r.angle_or("yaw_deg", 0.0)};
    check_free(s, r, p.x, p.y);
    // A robot cannot start with its body inside a wall or an obstacle.
    if (const double clear = s.clearance(p.x, p.y); clear < s.robot.radius)
      r.fail(fmt::format("the footprint at ({}, {}) (radius {} m) overlaps a wall or an obstacle: only {:.3f} m clear",
                         p.x, p.y, s.robot.radius, clear));
    for (std::size_t j = 0; j < s.starts.size(); ++j)
      if (std::hypot(p.x - s.starts[j].x, p.y - s.starts[j].y) < 2 * s.robot.radius)
        r.fail(fmt::format("starts closer than two footprint radii to robots[{}]", j));
    s.starts.push_back(p);
  }

  const json& waypoints = top.array("waypoints");
  if (waypoints.empty()) top.fail("\"waypoints\" is empty");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Reader r{source, waypoints[i], fmt::format("waypoints[{}]", i)};
    r.only({"x", "y", "heading_deg"});
    Waypoint w{r.number("x"), r.number("y"), std::nullopt};
    if (r.has("heading_deg")) w.heading = r.angle_or("heading_deg", 0.0);
    check_free(s, r, w.x, w.y);
    s.waypoints.push_back(w);
  }
  return s;
}

Scenario load_scenario(const std::filesystem::path& path) {
  return parse_scenario(parse_json_file(path), path.string());
}

Instance to_instance(const Scenario& scenario) {
  Instance instance;
  instance.name = scenario.name;
  instance.waypoints.resize(static_cast<Eigen::Index>(scenario.waypoints.size()), 2);
  for (std::size_t i = 0; i < scenario.waypoints.size(); ++i)
    instance.waypoints.row(static_cast<Eigen::Index>(i)) << scenario.waypoints[i].x, scenario.waypoints[i].y;
  instance.starts.resize(static_cast<Eigen::Index>(scenario.starts.size()), 2);
  for (std::size_t k = 0; k < scenario.starts.size(); ++k)
    instance.starts.row(static_cast<Eigen::Index>(k)) << scenario.starts[k].x, scenario.starts[k].y;
  return instance;
}

}  // namespace mrta::rollout
