// The rollout's local planner: where along the global path to steer (the
// carrot), and the (v, ω) a differential-drive robot commands next, picked in
// its dynamic window by maximising heading-to-carrot + progress + clearance +
// speed over a short horizon (a coarse grid of candidates, then NLopt's COBYLA
// from the best of them). Deterministic: no random starts.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "env/rollout/grid.hpp"
#include "env/rollout/scenario.hpp"

namespace mrta::rollout {

// An angle wrapped into [-π, π], rad.
double wrap_angle(double angle);

// The point `lookahead` metres (m) along `path` beyond the point of the path
// nearest `p`. `segment` is the progress along the path: it only moves forward,
// so a path that doubles back is followed in order.
Point carrot(const std::vector<Point>& path, std::size_t& segment, const Point& p, double lookahead);

// One local-planner decision for one robot.
struct LocalProblem {
  const Scenario* scenario = nullptr;  // obstacles, walls and the robot model
  double horizon = 1.5;                // s of look-ahead
  Pose pose;                           // where the robot is now
  Point goal;                          // the carrot
  std::vector<std::array<double, 4>> others;  // x, y (m), vx, vy (m/s) of the robots to keep clear of

  // The score of driving (v m/s, ω rad/s) for `horizon` seconds; below -9 for an
  // arc that comes closer than 5 cm to an obstacle, a wall or another robot.
  double score(double v, double omega) const;
};

// The best (v, ω) in the dynamic window around the current command (v, omega):
// what the robot model's accelerations allow within `dt` seconds. `evaluations`
// bounds COBYLA's score calls (0: the coarse grid alone).
std::pair<double, double> choose_command(const LocalProblem& problem, double v, double omega, double dt,
                                         int evaluations);

}  // namespace mrta::rollout
