#include "env/features.hpp"

#include <array>
#include <cmath>

#include "env/error.hpp"

namespace mrta {

namespace {

constexpr std::array<std::string_view, 2> xy_names{"x", "y"};
constexpr std::array<std::string_view, 8> relative_names{"x", "y", "dx", "dy", "dist", "cos", "sin", "depot"};
constexpr std::array<std::string_view, 6> robot_names{"has_dock", "x", "y", "dx", "dy", "dist"};

Eigen::RowVector2d centroid(const Points& unit) {
  return unit.rows() > 0 ? Eigen::RowVector2d(unit.colwise().mean()) : Eigen::RowVector2d::Zero();
}

}  // namespace

WaypointLayout parse_waypoint_layout(std::string_view name) {
  if (name == "xy") return WaypointLayout::xy;
  if (name == "relative") return WaypointLayout::relative;
  throw Error("unknown waypoint feature layout '" + std::string(name) + "' (known: xy, relative)");
}

std::string_view to_string(WaypointLayout layout) { return layout == WaypointLayout::xy ? "xy" : "relative"; }

std::span<const std::string_view> feature_names(WaypointLayout layout) {
  if (layout == WaypointLayout::xy) return xy_names;
  return relative_names;
}

std::span<const std::string_view> robot_feature_names() { return robot_names; }

void waypoint_features(WaypointLayout layout, const Points& unit, const ProblemDef& problem, const Points& docks,
                       Eigen::Ref<RowMatrix> out) {
  out.leftCols(2) = unit;
  if (layout == WaypointLayout::xy) return;
  const Eigen::Index n = unit.rows();
  const bool shared = problem.depot == DepotKind::shared;
  const bool own_docks = problem.depot == DepotKind::starts && docks.rows() > 0;
  const Eigen::RowVector2d middle = centroid(unit);
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::RowVector2d reference = middle;
    if (shared) {
      reference = unit.row(problem.depot_index);
    } else if (own_docks) {
      Eigen::Index nearest = 0;
      (docks.rowwise() - unit.row(i)).rowwise().squaredNorm().minCoeff(&nearest);
      reference = docks.row(nearest);
    }
    const Eigen::RowVector2d d = unit.row(i) - reference;
    const double dist = d.norm();
    out(i, 2) = d.x();
    out(i, 3) = d.y();
    out(i, 4) = dist;
    // A waypoint on its reference point has no direction: (0, 0) rather than NaN.
    out(i, 5) = dist > 0 ? d.x() / dist : 0.0;
    out(i, 6) = dist > 0 ? d.y() / dist : 0.0;
    out(i, 7) = shared && i == problem.depot_index ? 1.0 : 0.0;
  }
}

void robot_features(const Points& unit, const ProblemDef& problem, const Points& docks, Eigen::Ref<RowMatrix> out) {
  out.setZero();
  if (problem.depot != DepotKind::starts) return;
  if (docks.rows() != out.rows())
    throw Error("robot features: " + std::to_string(docks.rows()) + " docks for " + std::to_string(out.rows()) +
                " robots");
  const Eigen::RowVector2d middle = centroid(unit);
  for (Eigen::Index k = 0; k < docks.rows(); ++k) {
    const Eigen::RowVector2d d = docks.row(k) - middle;
    out(k, 0) = 1.0;
    out(k, 1) = docks(k, 0);
    out(k, 2) = docks(k, 1);
    out(k, 3) = d.x();
    out(k, 4) = d.y();
    out(k, 5) = d.norm();
  }
}

}  // namespace mrta
