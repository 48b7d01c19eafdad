#include "env/rollout/local_planner.hpp"

#include <algorithm>
#include <exception>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <numbers>

namespace mrta::rollout {

namespace {
constexpr double pi = std::numbers::pi;

double objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  return static_cast<const LocalProblem*>(data)->score(x[0], x[1]);
}
}  // namespace

double wrap_angle(double angle) { return std::remainder(angle, 2.0 * pi); }

// The carrot: `lookahead` metres along the path beyond the point nearest the robot.
Point carrot(const std::vector<Point>& path, std::size_t& segment, const Point& p, double lookahead) {
  if (path.size() < 2) return path.back();
  // Advance the segment while the next one is nearer (monotone progress).
  auto nearest_on = [&](std::size_t s, double& t) {
    const Point a = path[s], b = path[s + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
  };
  double t = 0.0, best = nearest_on(segment, t);
  for (std::size_t s = segment + 1; s + 1 < path.size(); ++s) {
    double ts = 0.0;
    const double d = nearest_on(s, ts);
    if (d < best) {
      best = d;
      segment = s;
    }
  }
  nearest_on(segment, t);
  // Walk forward from the nearest point.
  Point at{path[segment].x + t * (path[segment + 1].x - path[segment].x),
           path[segment].y + t * (path[segment + 1].y - path[segment].y)};
  double left = lookahead;
  for (std::size_t s = segment; s + 1 < path.size(); ++s) {
    const Point b = path[s + 1];
    const double d = std::hypot(b.x - at.x, b.y - at.y);
    if (d >= left) return {at.x + (b.x - at.x) * left / d, at.y + (b.y - at.y) * left / d};
    left -= d;
    at = b;
  }
  return path.back();
}

double LocalProblem::score(double v, double omega) const {
  const double r = scenario->robot.radius;
  const int steps = 10;
  const double dt = horizon / steps;
  double x = pose.x, y = pose.y, yaw = pose.yaw, clearance = std::numeric_limits<double>::infinity();
  for (int i = 1; i <= steps; ++i) {
    x += v * std::cos(yaw + 0.5 * omega * dt) * dt;
    y += v * std::sin(yaw + 0.5 * omega * dt) * dt;
    yaw += omega * dt;
    clearance = std::min(clearance, scenario->clearance(x, y) - r);
    for (const auto& o : others)
      // Other robots are given a wider berth than walls: they move, and this estimate of where is rough.
      clearance = std::min(clearance, std::hypot(x - o[0] - o[2] * i * dt, y - o[1] - o[3] * i * dt) - 2 * r - 0.1);
  }
  const double d0 = std::hypot(goal.x - pose.x, goal.y - pose.y);
  const double d1 = std::hypot(goal.x - x, goal.y - y);
  const double heading = 1.0 - std::abs(wrap_angle(std::atan2(goal.y - y, goal.x - x) - yaw)) / pi;
  const double progress = (d0 - d1) / (scenario->robot.max_linear_speed * horizon);
  const double speed = v / scenario->robot.max_linear_speed;
  const double safe = 0.05;  // m: closer than this along the arc is refused
  if (clearance < safe) return -10.0 + clearance;
  return heading + 1.5 * progress + 0.3 * std::min(clearance, 0.5) + 0.2 * speed;
}

std::pair<double, double> choose_command(const LocalProblem& problem, double v, double omega, double dt,
                                         int evaluations) {
  const RobotModel& m = problem.scenario->robot;
  const double v_lo = std::max(0.0, v - m.max_linear_accel * dt);
  const double v_hi = std::min(m.max_linear_speed, v + m.max_linear_accel * dt);
  const double w_lo = std::max(-m.max_angular_speed, omega - m.max_angular_accel * dt);
  const double w_hi = std::min(m.max_angular_speed, omega + m.max_angular_accel * dt);
  // A coarse grid first: COBYLA is local, and the window is small enough to scan.
  double best_v = v_lo, best_w = std::clamp(omega, w_lo, w_hi), best = -1e300;
  constexpr int n = 5;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double cv = v_lo + (v_hi - v_lo) * i / (n - 1), cw = w_lo + (w_hi - w_lo) * j / (n - 1);
      const double s = problem.score(cv, cw);
      if (s > best) {
        best = s;
        best_v = cv;
        best_w = cw;
      }
    }
  if (v_hi - v_lo > 1e-9 && w_hi - w_lo > 1e-9 && evaluations > 0) {
    nlopt::opt opt(nlopt::LN_COBYLA, 2);
    opt.set_lower_bounds({v_lo, w_lo});
    opt.set_upper_bounds({v_hi, w_hi});
    opt.set_max_objective(objective, const_cast<LocalProblem*>(&problem));
    opt.set_maxeval(evaluations);
    opt.set_xtol_abs({1e-3, 1e-3});
    opt.set_initial_step({0.25 * (v_hi - v_lo), 0.25 * (w_hi - w_lo)});
    std::vector<double> x{best_v, best_w};
    double f = best;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // A roundoff stop still leaves x at the best point found; keep the grid's otherwise.
    }
    x[0] = std::clamp(x[0], v_lo, v_hi);
    x[1] = std::clamp(x[1], w_lo, w_hi);
    if (problem.score(x[0], x[1]) > best) return {x[0], x[1]};
  }
  return {best_v, best_w};
}

}  // namespace mrta::rollout
