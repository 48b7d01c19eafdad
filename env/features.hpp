// The observation's feature layouts: what an agent reads about each waypoint
// and each robot (the agent contract, agents/agent.hpp; docs/adding-an-agent.md).
//
// Waypoint features (M, N, F), all in unit-square units, for waypoint n at p:
//   layout "xy" (F = 2, the paper's):
//     0 x, 1 y        p
//   layout "relative" (F = 8):
//     0 x, 1 y        p
//     2 dx, 3 dy      p − r, r the instance's reference point:
//                       the shared depot (DepotKind::shared),
//                       the dock nearest to p (DepotKind::starts),
//                       the waypoints' centroid (free depots)
//     4 dist          |p − r|
//     5 cos, 6 sin    the direction of p − r ((0, 0) when p = r)
//     7 depot         1 for the shared depot's row, else 0
// Robot features (M, K, G = 6), robot k:
//     0 has_dock      1 if robot k leaves from its own dock (DepotKind::starts), else 0
//     1 x, 2 y        the dock
//     3 dx, 4 dy      the dock − the waypoints' centroid
//     5 dist          |dx, dy|
//   With free depots or a shared depot every robot's row is 0: the robots are
//   interchangeable, and an agent that needs them apart adds its own code.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "env/batch.hpp"
#include "env/instance.hpp"
#include "env/problem.hpp"

namespace mrta {

enum class WaypointLayout { xy, relative };

// "xy" | "relative"; anything else: mrta::Error listing both.
WaypointLayout parse_waypoint_layout(std::string_view name);
std::string_view to_string(WaypointLayout layout);
std::span<const std::string_view> feature_names(WaypointLayout layout);  // F names, in column order
inline int feature_count(WaypointLayout layout) { return static_cast<int>(feature_names(layout).size()); }

std::span<const std::string_view> robot_feature_names();  // G names, in column order
inline int robot_feature_count() { return static_cast<int>(robot_feature_names().size()); }

// Fills `out` (N×F, F = feature_count(layout)) for the waypoints `unit` (N×2,
// unit square) of one instance; `docks` (K×2, the same frame) are read for
// DepotKind::starts only.
void waypoint_features(WaypointLayout layout, const Points& unit, const ProblemDef& problem, const Points& docks,
                       Eigen::Ref<RowMatrix> out);

// Fills `out` (K×G) for one instance's robots.
void robot_features(const Points& unit, const ProblemDef& problem, const Points& docks, Eigen::Ref<RowMatrix> out);

}  // namespace mrta
