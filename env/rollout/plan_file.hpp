// A plan for the fleet: the routes of `mrta solve --json` output, read for a
// scenario (`mrta rollout`, `mrta export nav2`).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "env/rollout/legs.hpp"
#include "env/rollout/scenario.hpp"

namespace mrta::rollout {

// Reads the routes of `mrta solve --json` output and checks them against the
// scenario: one route per robot, every index a waypoint, none twice, and (when
// the plan carries them) the same number of waypoints at the same coordinates.
// "depot" is "none", "starts" or a shared depot's waypoint index ("0"), which
// no route may list; "open" is a bool. Absent, they are solve's defaults:
// "none" and false. Every problem is an mrta::Error naming `source`.
RolloutPlan read_plan(const std::filesystem::path& path, const Scenario& scenario);
RolloutPlan parse_plan(const nlohmann::json& document, const std::string& source, const Scenario& scenario);

}  // namespace mrta::rollout
