#include "env/rollout/robot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "env/rollout/local_planner.hpp"

namespace mrta::rollout {

Robot::Robot(b2World& world, const DriveContext& context, int index, const RobotReport& asked)
    : context_(&context), index_(index), legs_(asked.legs), seen_(asked.planned.size(), 0) {
  const Pose& s = context.scenario->starts[static_cast<std::size_t>(index)];
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position.Set(static_cast<float>(s.x), static_cast<float>(s.y));
  bd.angle = static_cast<float>(s.yaw);
  bd.userData.pointer = robot_base + static_cast<std::uintptr_t>(index);
  body_ = world.CreateBody(&bd);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(context.scenario->robot.radius);
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.density = 1.0f;
  fd.friction = 0.3f;
  body_->CreateFixture(&fd);
  last_ = {s.x, s.y};
}

Pose Robot::pose() const {
  return Pose{body_->GetPosition().x, body_->GetPosition().y, static_cast<double>(body_->GetAngle())};
}

void Robot::give_up(double clock, const std::string& reason, std::vector<Stop>& stops) {
  const Pose p = pose();
  const Leg& leg = legs_[leg_];
  stops.push_back({index_, leg.kind, leg.waypoint, clock, p.x, p.y, reason});
  ++leg_;
  mode_ = Mode::plan_leg;
}

void Robot::abandon_remaining(double clock, std::vector<Stop>& stops) {
  while (mode_ != Mode::done) {
    if (leg_ >= legs_.size()) {
      mode_ = Mode::done;
      break;
    }
    give_up(clock, "time limit", stops);
    if (leg_ >= legs_.size()) mode_ = Mode::done;
  }
}

bool Robot::advance_legs(double clock, const Pose& p, RobotReport& out, std::vector<Stop>& stops) {
  const RolloutDef& def = *context_->def;
  const RobotModel& model = context_->scenario->robot;
  const double control_dt = def.time_step * def.control_every;
  // Legs end or start here until the robot has something to drive.
  for (;;) {
    if (mode_ == Mode::done) return false;
    if (mode_ == Mode::plan_leg) {
      if (leg_ >= legs_.size()) {
        mode_ = Mode::done;
        out.completed = true;
        out.completion_s = clock;
        v_ = omega_ = 0.0;
        return false;
      }
      auto path = context_->grid->path({p.x, p.y}, legs_[leg_].target);
      if (!path) {
        give_up(clock, "no path on the grid", stops);
        continue;
      }
      path_ = std::move(*path);
      out.paths.push_back(path_);
      segment_ = 0;
      mode_ = Mode::drive;
      best_distance_ = std::numeric_limits<double>::infinity();
      best_time_ = clock;
    }
    const Leg& leg = legs_[leg_];
    const double distance = std::hypot(leg.target.x - p.x, leg.target.y - p.y);
    // Turning in place can drift a little: back to driving if it leaves the
    // tolerance, so a leg ends only where the visit check would count it.
    mode_ = distance <= def.position_tolerance ? Mode::turn : Mode::drive;
    if (mode_ == Mode::turn) {
      const double err = leg.heading ? wrap_angle(*leg.heading - p.yaw) : 0.0;
      if (std::abs(err) <= def.heading_tolerance && std::abs(omega_) <= model.max_angular_accel * control_dt) {
        // The shared depot is one pose: a robot home there leaves the floor, or
        // the first one back would keep every other from closing its loop.
        if (leg.kind == LegKind::close && context_->shared_depot) body_->SetEnabled(false);
        ++leg_;
        mode_ = Mode::plan_leg;
        continue;
      }
    }
    return true;
  }
}

void Robot::turn_in_place(const Pose& p, double dt) {
  // Stop, then the fastest rotation that can still brake on the heading.
  const RobotModel& model = context_->scenario->robot;
  const Leg& leg = legs_[leg_];
  const double err = leg.heading ? wrap_angle(*leg.heading - p.yaw) : 0.0;
  const double brake = std::sqrt(2.0 * model.max_angular_accel * std::abs(err));
  const double want = std::copysign(std::min({model.max_angular_speed, brake, 4.0 * std::abs(err)}), err);
  const double dw = model.max_angular_accel * dt;
  omega_ = std::clamp(want, omega_ - dw, omega_ + dw);
  v_ = std::max(0.0, v_ - model.max_linear_accel * dt);
}

bool Robot::drive(double clock, const Pose& p, const std::vector<Robot>& fleet, std::vector<Stop>& stops) {
  const RolloutDef& def = *context_->def;
  const Leg& leg = legs_[leg_];
  const double distance = std::hypot(leg.target.x - p.x, leg.target.y - p.y);
  if (distance < best_distance_ - 0.05) {
    best_distance_ = distance;
    best_time_ = clock;
  } else if (clock - best_time_ > def.stall_time) {
    give_up(clock, "stuck", stops);
    v_ = omega_ = 0.0;
    body_->SetLinearVelocity(b2Vec2(0, 0));
    body_->SetAngularVelocity(0);
    return false;
  }
  LocalProblem problem{context_->scenario, def.horizon, p, carrot(path_, segment_, {p.x, p.y}, def.lookahead), {}};
  // Deadlock breaking: a robot that has made no progress for yield_time
  // stops giving way to robots of higher index (they still avoid it).
  const bool assertive = clock - best_time_ > def.yield_time;
  for (const Robot& other : fleet)
    if (const b2Body& b = other.body(); other.index_ != index_ && !(assertive && other.index_ > index_) && b.IsEnabled())
      problem.others.push_back({b.GetPosition().x, b.GetPosition().y, b.GetLinearVelocity().x, b.GetLinearVelocity().y});
  std::tie(v_, omega_) = choose_command(problem, v_, omega_, def.time_step * def.control_every, def.optimiser_evaluations);
  return true;
}

void Robot::control(double clock, const std::vector<Robot>& fleet, RobotReport& out, std::vector<Stop>& stops,
                    std::vector<TraceRow>& trace) {
  const Pose p = pose();
  if (!advance_legs(clock, p, out, stops)) return;
  if (mode_ == Mode::turn)
    turn_in_place(p, context_->def->time_step * context_->def->control_every);
  else if (!drive(clock, p, fleet, stops))
    return;
  trace.push_back({clock, index_, p.x, p.y, p.yaw, v_, omega_});
}

void Robot::apply_command() {
  const double yaw = body_->GetAngle();
  const double v = mode_ == Mode::done ? 0.0 : v_, omega = mode_ == Mode::done ? 0.0 : omega_;
  body_->SetLinearVelocity(b2Vec2(static_cast<float>(v * std::cos(yaw)), static_cast<float>(v * std::sin(yaw))));
  body_->SetAngularVelocity(static_cast<float>(omega));
}

void Robot::observe_visits(RobotReport& out) {
  const RolloutDef& def = *context_->def;
  const Pose p = pose();
  for (std::size_t i = 0; i < out.planned.size(); ++i) {
    if (seen_[i]) continue;
    const Waypoint& w = context_->scenario->waypoints[static_cast<std::size_t>(out.planned[i])];
    if (std::hypot(w.x - p.x, w.y - p.y) > def.position_tolerance) continue;
    if (w.heading && std::abs(wrap_angle(*w.heading - p.yaw)) > def.heading_tolerance) continue;
    seen_[i] = 1;
    out.visited.push_back(out.planned[i]);
  }
}

void Robot::record_motion(bool sample, RobotReport& out) {
  const Point now{body_->GetPosition().x, body_->GetPosition().y};
  out.distance_m += std::hypot(now.x - last_.x, now.y - last_.y);
  last_ = now;
  if (sample) out.trajectory.push_back(now);
}

}  // namespace mrta::rollout
