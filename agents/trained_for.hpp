// What a model was trained on: recorded in its checkpoint ("trained" in the
// header, agents/checkpoint.hpp), so that a model is not run, silently, on a
// problem it has never seen. check_fit says what does not fit: a depot kind
// (or a K) it was not trained for is an error (the CLI's --force overrides it);
// another objective, open or closed tours, or N is a warning. min_per_robot is
// not checked: inference repairs every allocation to meet it.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "env/problem.hpp"

namespace mrta {

struct TrainedFor {
  Objective objective = Objective::sum;
  DepotKind depot = DepotKind::none;  // shared: waypoint 0 of every training instance was the depot
  bool open = false;
  int min_per_robot = 1;
  int robots_min = 3, robots_max = 3;        // K drawn per step from this range
  int waypoints_min = 50, waypoints_max = 50;  // N drawn per step from this range
  std::string distribution = "uniform";      // uniform, clustered, mixed, apart, varied, or map:<scenario name>

  bool operator==(const TrainedFor&) const = default;
};

// {"objective": "max", "depot": "first" | "none" | "starts", "open": false, "min_per_robot": 1,
//  "robots": [2, 10], "waypoints": [20, 200], "distribution": "mixed"}
nlohmann::json to_json(const TrainedFor& record);
// The same; a missing key, a wrong type or an inconsistent range: mrta::Error naming `source`.
TrainedFor trained_for_from_json(const nlohmann::json& j, const std::string& source);

// One line for people: "max, shared depot, K 2..10, N 20..200, mixed".
std::string describe(const TrainedFor& record);

struct FitCheck {
  std::vector<std::string> errors;    // the model was not trained for this at all
  std::vector<std::string> warnings;  // it may still work, less well
};
// `problem` on `waypoints` waypoints against the record.
FitCheck check_fit(const TrainedFor& record, const ProblemDef& problem, int waypoints);

}  // namespace mrta
