#include "agents/trained_for.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "env/error.hpp"

namespace mrta {

namespace {

std::string depot_word(DepotKind depot) {
  switch (depot) {
    case DepotKind::none: return "none";
    case DepotKind::shared: return "first";
    case DepotKind::starts: return "starts";
  }
  return "none";
}

std::string depot_phrase(DepotKind depot) {
  switch (depot) {
    case DepotKind::none: return "free depots";
    case DepotKind::shared: return "a shared depot";
    case DepotKind::starts: return "per-robot docks";
  }
  return "free depots";
}

std::string range(int lo, int hi) { return lo == hi ? std::to_string(lo) : fmt::format("{}..{}", lo, hi); }

}  // namespace

nlohmann::json to_json(const TrainedFor& r) {
  return {{"objective", std::string(to_string(r.objective))},
          {"depot", depot_word(r.depot)},
          {"open", r.open},
          {"min_per_robot", r.min_per_robot},
          {"robots", {r.robots_min, r.robots_max}},
          {"waypoints", {r.waypoints_min, r.waypoints_max}},
          {"distribution", r.distribution}};
}

TrainedFor trained_for_from_json(const nlohmann::json& j, const std::string& source) {
  TrainedFor r;
  try {
    r.objective = parse_objective(j.at("objective").get<std::string>());
    const std::string depot = j.at("depot").get<std::string>();
    if (depot == "none") r.depot = DepotKind::none;
    else if (depot == "first") r.depot = DepotKind::shared;
    else if (depot == "starts") r.depot = DepotKind::starts;
    else throw Error("unknown depot '" + depot.substr(0, 20) + "' (known: none, first, starts)");
    r.open = j.at("open").get<bool>();
    r.min_per_robot = j.at("min_per_robot").get<int>();
    const auto robots = j.at("robots").get<std::vector<int>>();
    const auto waypoints = j.at("waypoints").get<std::vector<int>>();
    if (robots.size() != 2 || waypoints.size() != 2) throw Error("robots and waypoints must be [min, max] pairs");
    r.robots_min = robots[0];
    r.robots_max = robots[1];
    r.waypoints_min = waypoints[0];
    r.waypoints_max = waypoints[1];
    r.distribution = j.at("distribution").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(source + ": bad training record: " + e.what());
  } catch (const Error& e) {
    throw Error(source + ": bad training record: " + e.what());
  }
  if (r.robots_min < 1 || r.robots_max < r.robots_min || r.waypoints_min < 1 || r.waypoints_max < r.waypoints_min ||
      r.min_per_robot < 0)
    throw Error(source + ": bad training record: empty or negative ranges");
  return r;
}

std::string describe(const TrainedFor& r) {
  return fmt::format("{}, {}{}, K {}, N {}, {}", to_string(r.objective), depot_phrase(r.depot),
                     r.open ? ", open tours" : "", range(r.robots_min, r.robots_max),
                     range(r.waypoints_min, r.waypoints_max), r.distribution);
}

FitCheck check_fit(const TrainedFor& r, const ProblemDef& problem, int waypoints) {
  FitCheck fit;
  if (problem.depot != r.depot)
    fit.errors.push_back(fmt::format("trained with {}, the problem has {}", depot_phrase(r.depot), depot_phrase(problem.depot)));
  if (problem.robots < r.robots_min || problem.robots > r.robots_max)
    fit.errors.push_back(fmt::format("trained for K {}, the problem has K = {}", range(r.robots_min, r.robots_max),
                                     problem.robots));
  if (problem.objective != r.objective)
    fit.warnings.push_back(fmt::format("trained for the {} objective, the problem asks for {}", to_string(r.objective),
                                       to_string(problem.objective)));
  if (problem.open != r.open)
    fit.warnings.push_back(r.open ? "trained on open tours, the problem's are closed"
                                  : "trained on closed tours, the problem's are open");
  if (waypoints < r.waypoints_min || waypoints > r.waypoints_max)
    fit.warnings.push_back(fmt::format("trained on N {}, the problem has N = {}", range(r.waypoints_min, r.waypoints_max),
                                       waypoints));
  return fit;
}

}  // namespace mrta
