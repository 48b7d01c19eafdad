#include "env/rollout/rollout.hpp"

#include <box2d/box2d.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <nlopt.hpp>
#include <numbers>

#include "env/error.hpp"
#include "env/json_file.hpp"

namespace mrta::rollout {

namespace {
using nlohmann::json;
constexpr double pi = std::numbers::pi;

double wrap(double angle) { return std::remainder(angle, 2.0 * pi); }  // into [-π, π]

// Body user data: which robot, obstacle or wall a fixture belongs to.
constexpr std::uintptr_t wall_tag = 1;
constexpr std::uintptr_t obstacle_base = 1000;
constexpr std::uintptr_t robot_base = 1000000;

struct ContactRecorder : b2ContactListener {
  std::vector<Contact>* contacts = nullptr;
  const double* clock = nullptr;

  void BeginContact(b2Contact* contact) override {
    b2Body* a = contact->GetFixtureA()->GetBody();
    b2Body* b = contact->GetFixtureB()->GetBody();
    std::uintptr_t ta = a->GetUserData().pointer, tb = b->GetUserData().pointer;
    if (ta < robot_base) {
      std::swap(ta, tb);
      std::swap(a, b);
    }
    if (ta < robot_base) return;  // static-static: never happens
    Contact c;
    c.time_s = *clock;
    c.robot = static_cast<int>(ta - robot_base);
    c.x = a->GetPosition().x;
    c.y = a->GetPosition().y;
    if (tb >= robot_base) {
      c.with = "robot";
      c.other = static_cast<int>(tb - robot_base);
      if (c.other < c.robot) std::swap(c.other, c.robot);
    } else if (tb >= obstacle_base) {
      c.with = "obstacle";
      c.other = static_cast<int>(tb - obstacle_base);
    } else {
      c.with = "wall";
    }
    contacts->push_back(c);
  }
};

enum class Mode { plan_leg, drive, turn, done };

struct RobotState {
  b2Body* body = nullptr;
  std::vector<Leg> legs;
  std::size_t leg = 0;
  std::vector<char> seen;  // per planned position: visited yet
  Mode mode = Mode::plan_leg;
  std::vector<Point> path;
  std::size_t segment = 0;  // progress along `path`
  double v = 0.0, omega = 0.0;  // commanded
  double best_distance = 0.0, best_time = 0.0;  // stall detection
  Point last;
};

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

// One local-planner decision for one robot.
struct LocalProblem {
  const Scenario* scenario;
  const RolloutDef* def;
  Pose pose;
  Point goal;
  std::vector<std::array<double, 4>> others;  // x, y, vx, vy of the other robots

  double score(double v, double omega) const {
    const double r = scenario->robot.radius;
    const int steps = 10;
    const double dt = def->horizon / steps;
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
    const double heading = 1.0 - std::abs(wrap(std::atan2(goal.y - y, goal.x - x) - yaw)) / pi;
    const double progress = (d0 - d1) / (scenario->robot.max_linear_speed * def->horizon);
    const double speed = v / scenario->robot.max_linear_speed;
    const double safe = 0.05;  // m: closer than this along the arc is refused
    if (clearance < safe) return -10.0 + clearance;
    return heading + 1.5 * progress + 0.3 * std::min(clearance, 0.5) + 0.2 * speed;
  }
};

double objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  return static_cast<const LocalProblem*>(data)->score(x[0], x[1]);
}

// The best (v, ω) in the dynamic window around the current command.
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

b2Body* static_box(b2World& world, double cx, double cy, double hw, double hh, double angle, std::uintptr_t tag) {
  b2BodyDef bd;
  bd.type = b2_staticBody;
  bd.userData.pointer = tag;
  b2Body* body = world.CreateBody(&bd);
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(hw), static_cast<float>(hh),
                 b2Vec2(static_cast<float>(cx), static_cast<float>(cy)), static_cast<float>(angle));
  body->CreateFixture(&shape, 0.0f);
  return body;
}
}  // namespace

// ---------------------------------------------------------------- plan

RolloutPlan parse_plan(const json& document, const std::string& source, const Scenario& scenario) {
  auto fail = [&](const std::string& problem) { throw Error(source + ": " + problem); };
  if (!document.is_object()) fail("expected the JSON object that `mrta solve --json` prints");
  if (!document.contains("routes")) fail("missing \"routes\" (expected the output of `mrta solve --json`)");
  const int n = static_cast<int>(scenario.waypoints.size());
  if (document.contains("waypoints") && (!document["waypoints"].is_number_integer() || document["waypoints"] != n))
    fail(fmt::format("the plan has {} waypoints but scenario {} has {}", document["waypoints"].dump(), scenario.name, n));
  if (document.contains("coordinates")) {
    const json& c = document["coordinates"];
    if (!c.is_array() || c.size() != static_cast<std::size_t>(n))
      fail(fmt::format("\"coordinates\" must list the scenario's {} waypoints", n));
    for (int i = 0; i < n; ++i) {
      const json& p = c[static_cast<std::size_t>(i)];
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
          std::hypot(p[0].get<double>() - scenario.waypoints[static_cast<std::size_t>(i)].x,
                     p[1].get<double>() - scenario.waypoints[static_cast<std::size_t>(i)].y) > 1e-6)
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
      fail(fmt::format("\"depot\" is {}: expected \"none\", \"starts\" or a waypoint index such as \"0\"", d.dump()));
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

// ---------------------------------------------------------------- rollout

Report run_rollout(const Scenario& scenario, const RolloutPlan& plan, const RolloutDef& def) {
  const int robots = static_cast<int>(scenario.starts.size());
  if (static_cast<int>(plan.routes.size()) != robots)
    throw Error(fmt::format("{}: the plan has {} routes for {} robots", scenario.name, plan.routes.size(), robots));
  if (!(def.time_step > 0.0) || def.control_every < 1 || !(def.time_limit >= 0.0) || !(def.horizon > 0.0))
    throw Error(scenario.name + ": rollout needs time_step > 0, control_every >= 1, time_limit >= 0, horizon > 0");
  const OccupancyGrid grid(scenario, def.grid);
  const RobotModel& model = scenario.robot;

  Report report;
  report.scenario = scenario.name;
  report.robots.resize(static_cast<std::size_t>(robots));
  double longest = 0.0;  // the longest robot's legs as straight lines, m
  for (int k = 0; k < robots; ++k) {
    RobotReport& out = report.robots[static_cast<std::size_t>(k)];
    RobotLegs asked = robot_legs(scenario, plan, grid, k);
    out.planned = std::move(asked.planned);
    out.legs = std::move(asked.legs);
    double length = 0.0;
    Point at{scenario.starts[static_cast<std::size_t>(k)].x, scenario.starts[static_cast<std::size_t>(k)].y};
    for (const Leg& leg : out.legs) {
      length += std::hypot(leg.target.x - at.x, leg.target.y - at.y);
      at = leg.target;
    }
    longest = std::max(longest, length);
  }
  report.time_limit_s = def.time_limit > 0 ? def.time_limit : 120.0 + 3.0 * longest / model.max_linear_speed;

  // The world: no gravity (a top view), static obstacles and walls, one disc per robot.
  b2World world(b2Vec2(0.0f, 0.0f));
  double clock = 0.0;
  ContactRecorder recorder;
  recorder.contacts = &report.collisions;
  recorder.clock = &clock;
  world.SetContactListener(&recorder);
  const double w = scenario.width, h = scenario.height;
  static_box(world, w / 2, -0.5, w / 2 + 1, 0.5, 0, wall_tag);
  static_box(world, w / 2, h + 0.5, w / 2 + 1, 0.5, 0, wall_tag);
  static_box(world, -0.5, h / 2, 0.5, h / 2 + 1, 0, wall_tag);
  static_box(world, w + 0.5, h / 2, 0.5, h / 2 + 1, 0, wall_tag);
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const Obstacle& o = scenario.obstacles[i];
    if (o.shape == Obstacle::Shape::rectangle) {
      static_box(world, o.x, o.y, o.width / 2, o.height / 2, o.angle, obstacle_base + i);
    } else {
      b2BodyDef bd;
      bd.type = b2_staticBody;
      bd.userData.pointer = obstacle_base + i;
      bd.position.Set(static_cast<float>(o.x), static_cast<float>(o.y));
      b2CircleShape shape;
      shape.m_radius = static_cast<float>(o.radius);
      world.CreateBody(&bd)->CreateFixture(&shape, 0.0f);
    }
  }
  std::vector<RobotState> state(static_cast<std::size_t>(robots));
  for (int k = 0; k < robots; ++k) {
    const Pose& s = scenario.starts[static_cast<std::size_t>(k)];
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(s.x), static_cast<float>(s.y));
    bd.angle = static_cast<float>(s.yaw);
    bd.userData.pointer = robot_base + static_cast<std::uintptr_t>(k);
    RobotState& r = state[static_cast<std::size_t>(k)];
    r.body = world.CreateBody(&bd);
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(model.radius);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = 1.0f;
    fd.friction = 0.3f;
    r.body->CreateFixture(&fd);
    r.legs = report.robots[static_cast<std::size_t>(k)].legs;
    r.seen.assign(report.robots[static_cast<std::size_t>(k)].planned.size(), 0);
    r.last = {s.x, s.y};
    report.robots[static_cast<std::size_t>(k)].trajectory.push_back(r.last);
  }

  auto pose_of = [](const b2Body* body) {
    return Pose{body->GetPosition().x, body->GetPosition().y, static_cast<double>(body->GetAngle())};
  };
  auto give_up = [&](int k, const std::string& reason) {
    RobotState& r = state[static_cast<std::size_t>(k)];
    const Pose p = pose_of(r.body);
    const Leg& leg = r.legs[r.leg];
    report.stops.push_back({k, leg.kind, leg.waypoint, clock, p.x, p.y, reason});
    ++r.leg;
    r.mode = Mode::plan_leg;
  };
  // The physical check of a visit, at every physics step: which of its own
  // planned waypoints each robot is on, facing the required way.
  auto observe_visits = [&] {
    for (int k = 0; k < robots; ++k) {
      RobotState& r = state[static_cast<std::size_t>(k)];
      RobotReport& out = report.robots[static_cast<std::size_t>(k)];
      const Pose p = pose_of(r.body);
      for (std::size_t i = 0; i < out.planned.size(); ++i) {
        if (r.seen[i]) continue;
        const Waypoint& w = scenario.waypoints[static_cast<std::size_t>(out.planned[i])];
        if (std::hypot(w.x - p.x, w.y - p.y) > def.position_tolerance) continue;
        if (w.heading && std::abs(wrap(*w.heading - p.yaw)) > def.heading_tolerance) continue;
        r.seen[i] = 1;
        out.visited.push_back(out.planned[i]);
      }
    }
  };
  observe_visits();  // a robot may start on one of its waypoints
  auto separation = [&] {
    double gap = std::numeric_limits<double>::infinity();
    for (int a = 0; a < robots; ++a)
      for (int b = a + 1; b < robots; ++b) {
        const b2Body* ba = state[static_cast<std::size_t>(a)].body;
        const b2Body* bb = state[static_cast<std::size_t>(b)].body;
        if (!ba->IsEnabled() || !bb->IsEnabled()) continue;  // off the floor at the shared depot
        gap = std::min(gap, static_cast<double>((ba->GetPosition() - bb->GetPosition()).Length()) - 2.0 * model.radius);
      }
    return gap;
  };
  report.min_separation_m = robots > 1 ? separation() : 0.0;

  const double control_dt = def.time_step * def.control_every;
  long long step = 0;
  for (;;) {
    bool all_done = true;
    for (const auto& r : state) all_done &= r.mode == Mode::done;
    if (all_done) break;
    if (clock >= report.time_limit_s) {
      report.time_limit_reached = true;
      for (int k = 0; k < robots; ++k)
        while (state[static_cast<std::size_t>(k)].mode != Mode::done) {
          RobotState& r = state[static_cast<std::size_t>(k)];
          if (r.leg >= r.legs.size()) {
            r.mode = Mode::done;
            break;
          }
          give_up(k, "time limit");
          if (r.leg >= r.legs.size()) r.mode = Mode::done;
        }
      break;
    }

    if (step % def.control_every == 0) {
      for (int k = 0; k < robots; ++k) {
        RobotState& r = state[static_cast<std::size_t>(k)];
        RobotReport& out = report.robots[static_cast<std::size_t>(k)];
        const Pose p = pose_of(r.body);
        // Legs end or start here until the robot has something to drive.
        for (;;) {
          if (r.mode == Mode::done) break;
          if (r.mode == Mode::plan_leg) {
            if (r.leg >= r.legs.size()) {
              r.mode = Mode::done;
              out.completed = true;
              out.completion_s = clock;
              r.v = r.omega = 0.0;
              break;
            }
            auto path = grid.path({p.x, p.y}, r.legs[r.leg].target);
            if (!path) {
              give_up(k, "no path on the grid");
              continue;
            }
            r.path = std::move(*path);
            out.paths.push_back(r.path);
            r.segment = 0;
            r.mode = Mode::drive;
            r.best_distance = std::numeric_limits<double>::infinity();
            r.best_time = clock;
          }
          const Leg& leg = r.legs[r.leg];
          const double distance = std::hypot(leg.target.x - p.x, leg.target.y - p.y);
          // Turning in place can drift a little: back to driving if it leaves the
          // tolerance, so a leg ends only where the visit check would count it.
          r.mode = distance <= def.position_tolerance ? Mode::turn : Mode::drive;
          if (r.mode == Mode::turn) {
            const double err = leg.heading ? wrap(*leg.heading - p.yaw) : 0.0;
            if (std::abs(err) <= def.heading_tolerance && std::abs(r.omega) <= model.max_angular_accel * control_dt) {
              // The shared depot is one pose: a robot home there leaves the floor, or
              // the first one back would keep every other from closing its loop.
              if (leg.kind == LegKind::close && plan.depot == DepotKind::shared) r.body->SetEnabled(false);
              ++r.leg;
              r.mode = Mode::plan_leg;
              continue;
            }
          }
          break;
        }
        if (r.mode == Mode::done) continue;

        if (r.mode == Mode::turn) {
          // Turn in place: stop, then the fastest rotation that can still brake on the heading.
          const Leg& leg = r.legs[r.leg];
          const double err = leg.heading ? wrap(*leg.heading - p.yaw) : 0.0;
          const double brake = std::sqrt(2.0 * model.max_angular_accel * std::abs(err));
          const double want = std::copysign(std::min({model.max_angular_speed, brake, 4.0 * std::abs(err)}), err);
          const double dw = model.max_angular_accel * control_dt;
          r.omega = std::clamp(want, r.omega - dw, r.omega + dw);
          r.v = std::max(0.0, r.v - model.max_linear_accel * control_dt);
        } else {
          const Leg& leg = r.legs[r.leg];
          const double distance = std::hypot(leg.target.x - p.x, leg.target.y - p.y);
          if (distance < r.best_distance - 0.05) {
            r.best_distance = distance;
            r.best_time = clock;
          } else if (clock - r.best_time > def.stall_time) {
            give_up(k, "stuck");
            r.v = r.omega = 0.0;
            r.body->SetLinearVelocity(b2Vec2(0, 0));
            r.body->SetAngularVelocity(0);
            continue;
          }
          LocalProblem problem{&scenario, &def, p, carrot(r.path, r.segment, {p.x, p.y}, def.lookahead), {}};
          // Deadlock breaking: a robot that has made no progress for yield_time
          // stops giving way to robots of higher index (they still avoid it).
          const bool assertive = clock - r.best_time > def.yield_time;
          for (int o = 0; o < robots; ++o)
            if (const b2Body* b = state[static_cast<std::size_t>(o)].body;
                o != k && !(assertive && o > k) && b->IsEnabled()) {
              problem.others.push_back({b->GetPosition().x, b->GetPosition().y, b->GetLinearVelocity().x,
                                        b->GetLinearVelocity().y});
            }
          std::tie(r.v, r.omega) = choose_command(problem, r.v, r.omega, control_dt, def.optimiser_evaluations);
        }
        report.trace.push_back({clock, k, p.x, p.y, p.yaw, r.v, r.omega});
      }
    }

    // Differential drive: the wheels allow no sideways motion, so the command
    // is re-imposed every step; Box2D resolves any contact.
    for (auto& r : state) {
      const double yaw = r.body->GetAngle();
      const double v = r.mode == Mode::done ? 0.0 : r.v, omega = r.mode == Mode::done ? 0.0 : r.omega;
      r.body->SetLinearVelocity(b2Vec2(static_cast<float>(v * std::cos(yaw)), static_cast<float>(v * std::sin(yaw))));
      r.body->SetAngularVelocity(static_cast<float>(omega));
    }
    world.Step(static_cast<float>(def.time_step), 8, 3);
    clock = static_cast<double>(++step) * def.time_step;
    for (int k = 0; k < robots; ++k) {
      RobotState& r = state[static_cast<std::size_t>(k)];
      const Point now{r.body->GetPosition().x, r.body->GetPosition().y};
      report.robots[static_cast<std::size_t>(k)].distance_m += std::hypot(now.x - r.last.x, now.y - r.last.y);
      r.last = now;
      if (step % def.control_every == 0) report.robots[static_cast<std::size_t>(k)].trajectory.push_back(now);
    }
    if (robots > 1) report.min_separation_m = std::min(report.min_separation_m, separation());
    observe_visits();
  }

  report.simulated_s = clock;
  report.all_visited = true;
  report.makespan_s = 0.0;
  for (int k = 0; k < robots; ++k) {
    RobotReport& out = report.robots[static_cast<std::size_t>(k)];
    out.final_pose = pose_of(state[static_cast<std::size_t>(k)].body);
    report.makespan_s = std::max(report.makespan_s, out.completion_s.value_or(clock));
    auto position = [&](int wp) { return std::find(out.planned.begin(), out.planned.end(), wp) - out.planned.begin(); };
    // Out of order: visited before a waypoint planned ahead of it that was visited later.
    for (std::size_t i = 0; i < out.visited.size(); ++i)
      if (std::any_of(out.visited.begin() + static_cast<std::ptrdiff_t>(i) + 1, out.visited.end(),
                      [&](int later) { return position(later) < position(out.visited[i]); }))
        out.out_of_order.push_back(out.visited[i]);
    const auto& seen = state[static_cast<std::size_t>(k)].seen;
    for (std::size_t i = 0; i < out.planned.size(); ++i)
      if (!seen[i]) out.missed.push_back(out.planned[i]);
    report.all_visited &= out.missed.empty();
  }
  return report;
}

// ---------------------------------------------------------------- output

nlohmann::json to_json(const Report& report) {
  auto round = [](double x) { return std::round(x * 1e6) / 1e6; };
  json collisions = json::array(), robots = json::array(), stops = json::array();
  int robot_robot = 0, robot_obstacle = 0;
  for (const auto& c : report.collisions) {
    (c.with == "robot" ? robot_robot : robot_obstacle) += 1;
    collisions.push_back({{"time_s", round(c.time_s)}, {"robot", c.robot}, {"with", c.with}, {"other", c.other},
                          {"x", round(c.x)}, {"y", round(c.y)}});
  }
  auto waypoint_of = [](int waypoint) { return waypoint < 0 ? json("start") : json(waypoint); };
  for (std::size_t k = 0; k < report.robots.size(); ++k) {
    const RobotReport& r = report.robots[k];
    json legs = json::array();
    for (const Leg& leg : r.legs) legs.push_back({{"leg", std::string(to_string(leg.kind))}, {"waypoint", waypoint_of(leg.waypoint)}});
    robots.push_back({{"robot", k},
                      {"planned", r.planned},
                      {"legs", legs},
                      {"visited", r.visited},
                      {"missed", r.missed},
                      {"out_of_order", r.out_of_order},
                      {"completed", r.completed},
                      {"completion_s", r.completion_s ? json(round(*r.completion_s)) : json(nullptr)},
                      {"distance_m", round(r.distance_m)},
                      {"final_pose", {{"x", round(r.final_pose.x)}, {"y", round(r.final_pose.y)}, {"yaw", round(r.final_pose.yaw)}}}});
  }
  for (const auto& s : report.stops)
    stops.push_back({{"robot", s.robot},
                     {"leg", std::string(to_string(s.leg))},
                     {"waypoint", waypoint_of(s.waypoint)},
                     {"time_s", round(s.time_s)},
                     {"x", round(s.x)},
                     {"y", round(s.y)},
                     {"reason", s.reason}});
  const bool kept_apart = report.robots.size() < 2 || (robot_robot == 0 && report.min_separation_m > 0);
  return {{"scenario", report.scenario},
          {"collisions", collisions},
          {"robot_robot_contacts", robot_robot},
          {"robot_obstacle_contacts", robot_obstacle},
          {"min_separation_m", round(report.min_separation_m)},
          {"separation", kept_apart ? "kept" : "contact"},
          {"makespan_s", round(report.makespan_s)},
          {"simulated_s", round(report.simulated_s)},
          {"time_limit_s", round(report.time_limit_s)},
          {"time_limit_reached", report.time_limit_reached},
          {"all_visited", report.all_visited},
          {"robots", robots},
          {"stops", stops}};
}

std::string trace_csv(const Report& report) {
  std::string out = "time_s,robot,x,y,yaw,v,omega\n";
  for (const auto& t : report.trace)
    out += fmt::format("{:.2f},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", t.time_s, t.robot, t.x, t.y, t.yaw, t.v, t.omega);
  return out;
}

std::string rollout_svg(const Scenario& scenario, const Report& report) {
  constexpr double px = 40.0;  // pixels per metre
  const double W = scenario.width * px, H = scenario.height * px;
  auto X = [&](double x) { return x * px; };
  auto Y = [&](double y) { return H - y * px; };  // y up in the world, down in SVG
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\" stroke=\"black\"/>\n",
      W, H + 24, W, H + 24);
  svg += "<g id=\"obstacles\" fill=\"#999\">\n";
  for (const auto& o : scenario.obstacles) {
    if (o.shape == Obstacle::Shape::circle)
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\"/>\n", X(o.x), Y(o.y), o.radius * px);
    else
      svg += fmt::format(
          "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" transform=\"rotate({:.2f} {:.1f} {:.1f})\"/>\n",
          X(o.x - o.width / 2), Y(o.y + o.height / 2), o.width * px, o.height * px, -o.angle * 180.0 / pi, X(o.x), Y(o.y));
  }
  svg += "</g>\n";
  for (std::size_t k = 0; k < report.robots.size(); ++k) {
    const char* colour = colours[k % 8];
    const RobotReport& r = report.robots[k];
    svg += fmt::format("<g id=\"robot{}\">\n", k);
    for (const auto& leg : r.paths) {
      std::string points;
      for (const auto& p : leg) points += fmt::format("{:.1f},{:.1f} ", X(p.x), Y(p.y));
      svg += fmt::format("<polyline class=\"planned\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-dasharray=\"4 3\" opacity=\"0.6\"/>\n",
                         points, colour);
    }
    std::string driven;
    for (const auto& p : r.trajectory) driven += fmt::format("{:.1f},{:.1f} ", X(p.x), Y(p.y));
    svg += fmt::format("<polyline class=\"driven\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", driven, colour);
    const Pose& s = scenario.starts[k];
    svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"10\" height=\"10\" fill=\"{}\"/>\n", X(s.x) - 5, Y(s.y) - 5, colour);
    svg += "</g>\n";
  }
  for (std::size_t i = 0; i < scenario.waypoints.size(); ++i) {
    const Waypoint& wp = scenario.waypoints[i];
    svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"black\"/>\n", X(wp.x), Y(wp.y));
    if (wp.heading)
      svg += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"black\"/>\n", X(wp.x),
                         Y(wp.y), X(wp.x + 0.4 * std::cos(*wp.heading)), Y(wp.y + 0.4 * std::sin(*wp.heading)));
  }
  for (const auto& c : report.collisions)
    svg += fmt::format("<circle class=\"contact\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"7\" fill=\"none\" stroke=\"red\" stroke-width=\"2\"/>\n",
                       X(c.x), Y(c.y));
  svg += fmt::format(
      "<text x=\"6\" y=\"{:.0f}\" font-family=\"sans-serif\" font-size=\"14\">makespan {:.1f} s, {} contacts, min separation {:.2f} m</text>\n",
      H + 18, report.makespan_s, report.collisions.size(), report.min_separation_m);
  return svg + "</svg>\n";
}

}  // namespace mrta::rollout
