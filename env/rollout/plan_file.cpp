#include "env/rollout/plan_file.hpp"

#include <fmt/format.h>

#include <cmath>

#include "env/error.hpp"
#include "env/json_file.hpp"

namespace mrta::rollout {

using nlohmann::json;

RolloutPlan parse_plan(const json& document, const std::string& source, const Scenario& scenario) {
  auto fail = [&](const std::string& problem) { throw Error(source + ": " + problem); };
  if (!document.is_object()) fail("expected the JSON object that `mrta solve --json` prints");
  if (!document.contains("routes")) fail("missing \"routes\" (expected the output of `mrta solve --json`)");
  const int n = static_cast<int>(scenario.waypoints.size());
  if (document.contains("waypoints") && (!document["waypoints"].is_number_integer() || document["waypoints"] != n))
    fail(fmt::format("the plan has {} waypoints but scenario {} has {}", json_excerpt(document["waypoints"]), scenario.name, n));
  if (document.contains("coordinates")) {
    const json& c = document["coordinates"];
    if (!c.is_array() || c.size() != static_cast<std::size_t>(n))
      fail(fmt::format("\"coordinates\" must list the scenario's {} waypoints", n));
    for (int i = 0; i < n; ++i) {
      const json& p = c[static_cast<std::size_t>(i)];
      // Written !(d <= tolerance) so that a NaN distance fails too.
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
          !(std::hypot(p[0].get<double>() - scenario.waypoints[static_cast<std::size_t>(i)].x,
                       p[1].get<double>() - scenario.waypoints[static_cast<std::size_t>(i)].y) <= 1e-6))
        fail(fmt::format("coordinates[{}] is not scenario {}'s waypoint {}: a plan of another instance?", i,
                         scenario.name, i));
    }
  }
  const json& routes = document["routes"];
  if (!routes.is_array() || routes.size() != scenario.starts.size())
    fail(fmt::format("\"routes\" must be a list of {} routes, one per robot of scenario {}", scenario.starts.size(),
                     scenario.name));
  RolloutPlan plan;
  std::vector<int> seen(static_cast<std::size_t>(n), -1);
  for (std::size_t k = 0; k < routes.size(); ++k) {
    if (!routes[k].is_array()) fail(fmt::format("routes[{}] must be a list of waypoint indices", k));
    std::vector<int> route;
    for (std::size_t j = 0; j < routes[k].size(); ++j) {
      const json& v = routes[k][j];
      if (!v.is_number_integer()) fail(fmt::format("routes[{}][{}] is not a whole number", k, j));
      const long long w = v.get<long long>();
      if (w < 0 || w >= n) fail(fmt::format("routes[{}][{}] = {} is outside the waypoints 0..{}", k, j, w, n - 1));
      if (seen[static_cast<std::size_t>(w)] >= 0)
        fail(fmt::format("waypoint {} is on route {} and again on route {}", w, seen[static_cast<std::size_t>(w)], k));
      seen[static_cast<std::size_t>(w)] = static_cast<int>(k);
      route.push_back(static_cast<int>(w));
    }
    plan.routes.push_back(std::move(route));
  }
  if (document.contains("depot")) {
    const json& d = document["depot"];
    const std::string name = d.is_string() ? d.get<std::string>() : "";
    if (name == "starts") {
      plan.depot = DepotKind::starts;
    } else if (!name.empty() && name.find_first_not_of("0123456789") == std::string::npos) {
      plan.depot = DepotKind::shared;
      plan.depot_index = name.size() <= 9 ? std::stoi(name) : n;  // 10 digits or more would overflow: outside anyway
      if (plan.depot_index >= n) fail(fmt::format("depot {} is outside the waypoints 0..{}", name, n - 1));
      if (seen[static_cast<std::size_t>(plan.depot_index)] >= 0)
        fail(fmt::format("route {} lists the shared depot {}", seen[static_cast<std::size_t>(plan.depot_index)], name));
    } else if (name != "none") {
      fail(fmt::format("\"depot\" is {}: expected \"none\", \"starts\" or a waypoint index such as \"0\"", json_excerpt(d)));
    }
  }
  if (document.contains("open")) {
    if (!document["open"].is_boolean()) fail("\"open\" must be true or false");
    plan.open = document["open"].get<bool>();
  }
  return plan;
}

RolloutPlan read_plan(const std::filesystem::path& path, const Scenario& scenario) {
  return parse_plan(parse_json_file(path), path.string(), scenario);
}

}  // namespace mrta::rollout
