#include "env/rollout/rollout.hpp"

#include <box2d/box2d.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "env/error.hpp"
#include "env/rollout/robot.hpp"

namespace mrta::rollout {

namespace {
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

void static_box(b2World& world, double cx, double cy, double hw, double hh, double angle, std::uintptr_t tag) {
  b2BodyDef bd;
  bd.type = b2_staticBody;
  bd.userData.pointer = tag;
  b2Body* body = world.CreateBody(&bd);
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(hw), static_cast<float>(hh),
                 b2Vec2(static_cast<float>(cx), static_cast<float>(cy)), static_cast<float>(angle));
  body->CreateFixture(&shape, 0.0f);
}

// The walls around the workspace and every obstacle, as static bodies tagged for the contact report.
void build_map(b2World& world, const Scenario& scenario) {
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
}

// The smallest gap between two footprints on the floor (edge to edge), m; +inf with fewer than two.
double separation(const std::vector<Robot>& robots, double radius) {
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < robots.size(); ++a)
    for (std::size_t b = a + 1; b < robots.size(); ++b) {
      if (!robots[a].on_floor() || !robots[b].on_floor()) continue;  // off the floor at the shared depot
      const b2Vec2 d = robots[a].body().GetPosition() - robots[b].body().GetPosition();
      gap = std::min(gap, static_cast<double>(d.Length()) - 2.0 * radius);
    }
  return gap;
}
}  // namespace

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
  build_map(world, scenario);
  const DriveContext context{&scenario, &def, &grid, plan.depot == DepotKind::shared};
  std::vector<Robot> state;
  state.reserve(static_cast<std::size_t>(robots));
  for (int k = 0; k < robots; ++k) {
    RobotReport& out = report.robots[static_cast<std::size_t>(k)];
    state.emplace_back(world, context, k, out);
    out.trajectory.push_back({scenario.starts[static_cast<std::size_t>(k)].x, scenario.starts[static_cast<std::size_t>(k)].y});
  }

  // The physical check of a visit, at every physics step: which of its own
  // planned waypoints each robot is on, facing the required way.
  auto observe_visits = [&] {
    for (int k = 0; k < robots; ++k) state[static_cast<std::size_t>(k)].observe_visits(report.robots[static_cast<std::size_t>(k)]);
  };
  observe_visits();  // a robot may start on one of its waypoints
  report.min_separation_m = robots > 1 ? separation(state, model.radius) : 0.0;

  long long step = 0;
  for (;;) {
    if (std::all_of(state.begin(), state.end(), [](const Robot& r) { return r.done(); })) break;
    if (clock >= report.time_limit_s) {
      report.time_limit_reached = true;
      for (auto& r : state) r.abandon_remaining(clock, report.stops);
      break;
    }
    if (step % def.control_every == 0)
      for (int k = 0; k < robots; ++k)
        state[static_cast<std::size_t>(k)].control(clock, state, report.robots[static_cast<std::size_t>(k)],
                                                   report.stops, report.trace);

    // Differential drive: the command is re-imposed every step; Box2D resolves any contact.
    for (auto& r : state) r.apply_command();
    world.Step(static_cast<float>(def.time_step), 8, 3);
    clock = static_cast<double>(++step) * def.time_step;
    for (int k = 0; k < robots; ++k)
      state[static_cast<std::size_t>(k)].record_motion(step % def.control_every == 0,
                                                       report.robots[static_cast<std::size_t>(k)]);
    if (robots > 1) report.min_separation_m = std::min(report.min_separation_m, separation(state, model.radius));
    observe_visits();
  }

  report.simulated_s = clock;
  report.all_visited = true;
  report.makespan_s = 0.0;
  for (int k = 0; k < robots; ++k) {
    RobotReport& out = report.robots[static_cast<std::size_t>(k)];
    out.final_pose = state[static_cast<std::size_t>(k)].pose();
    report.makespan_s = std::max(report.makespan_s, out.completion_s.value_or(clock));
    settle_visits(out);
    report.all_visited &= out.missed.empty();
  }
  return report;
}

}  // namespace mrta::rollout
