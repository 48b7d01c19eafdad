// One simulated robot of the fleet rollout: a Box2D disc driven as a
// differential drive, and the controller that takes it through its legs
// (env/rollout/legs.hpp) in order. Per leg it plans a global path on the
// occupancy grid, follows it with the local planner (local_planner.hpp), and
// on arrival turns in place to the target's required heading. A leg it makes
// no progress on for `stall_time`, or has no grid path for, is abandoned and
// recorded as a Stop.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <string>
#include <vector>

#include "env/rollout/grid.hpp"
#include "env/rollout/report.hpp"
#include "env/rollout/rollout_def.hpp"
#include "env/rollout/scenario.hpp"

namespace mrta::rollout {

// Box2D user data of a body: which robot, obstacle or wall it is.
inline constexpr std::uintptr_t wall_tag = 1;
inline constexpr std::uintptr_t obstacle_base = 1000;
inline constexpr std::uintptr_t robot_base = 1000000;

// What every robot of one rollout shares.
struct DriveContext {
  const Scenario* scenario = nullptr;
  const RolloutDef* def = nullptr;
  const OccupancyGrid* grid = nullptr;
  bool shared_depot = false;  // robots home at the shared depot leave the floor (it is one pose)
};

class Robot {
 public:
  // Creates robot `index`'s body at its start pose in `world`; it will drive
  // `asked.legs` and watch for visits of `asked.planned`.
  Robot(b2World& world, const DriveContext& context, int index, const RobotReport& asked);

  int index() const { return index_; }
  Pose pose() const;
  bool done() const { return mode_ == Mode::done; }
  bool on_floor() const { return body_->IsEnabled(); }
  const b2Body& body() const { return *body_; }

  // One control decision at `clock` (s): ends the legs it has reached, plans the
  // next one's path, then picks (v, ω); appends to `out.paths`, `stops` and `trace`.
  // `fleet` is every robot, this one included (the others are kept clear of).
  void control(double clock, const std::vector<Robot>& fleet, RobotReport& out, std::vector<Stop>& stops,
               std::vector<TraceRow>& trace);
  // The time limit struck: every leg not yet done is abandoned.
  void abandon_remaining(double clock, std::vector<Stop>& stops);
  // Re-imposes the command on the body: the wheels allow no sideways motion.
  void apply_command();
  // Marks, in `out.visited`, the planned waypoints it now stands on facing the required way.
  void observe_visits(RobotReport& out);
  // After a physics step: adds the distance moved to `out.distance_m`, and (when
  // `sample`) the position to `out.trajectory`.
  void record_motion(bool sample, RobotReport& out);

 private:
  enum class Mode { plan_leg, drive, turn, done };
  void give_up(double clock, const std::string& reason, std::vector<Stop>& stops);
  // Ends reached legs and starts the next; false when the robot has nothing left this step.
  bool advance_legs(double clock, const Pose& p, RobotReport& out, std::vector<Stop>& stops);
  void turn_in_place(const Pose& p, double dt);
  // false: the leg was abandoned as stuck (no command this step).
  bool drive(double clock, const Pose& p, const std::vector<Robot>& fleet, std::vector<Stop>& stops);

  const DriveContext* context_;
  int index_;
  b2Body* body_ = nullptr;
  std::vector<Leg> legs_;
  std::size_t leg_ = 0;
  std::vector<char> seen_;  // per planned position (RobotReport::planned): visited yet
  Mode mode_ = Mode::plan_leg;
  std::vector<Point> path_;
  std::size_t segment_ = 0;                       // progress along path_
  double v_ = 0.0, omega_ = 0.0;                  // commanded, m/s and rad/s
  double best_distance_ = 0.0, best_time_ = 0.0;  // stall detection: nearest to the target so far, and when
  Point last_;                                    // where record_motion last saw it
};

}  // namespace mrta::rollout
