// The fleet rollout: a plan's tours driven by simulated differential-drive
// robots (env/rollout/robot.hpp) in a Box2D world, all at once. Each robot
// drives its legs (env/rollout/legs.hpp: depot, waypoints, loop closing or the
// return to its dock) in order; each leg gets a global path from the occupancy
// grid (env/rollout/grid.hpp); every control step a local planner
// (env/rollout/local_planner.hpp) picks (v, ω) in the dynamic window (the
// limits of RobotModel) by maximising heading-to-path + progress + clearance +
// speed with NLopt's COBYLA, started from the best of a coarse grid of
// candidates. On arrival the robot turns in place to the
// target's required heading. Box2D resolves contacts; a b2ContactListener
// records every robot-robot and robot-obstacle contact. What it observed is a
// Report (env/rollout/report.hpp).
//
// Visits are observed, not assumed: a robot visits one of its own planned
// waypoints the first time, at any physics step, its centre is within
// position_tolerance of it (and, if the waypoint requires a heading, its yaw
// within heading_tolerance of that), whichever leg it is driving. The
// controller still drives every leg in order, even to a waypoint it already
// passed over: Nav2's FollowWaypoints will drive every exported pose, and the
// rollout is the check of that hand-off, so its times and distances must be
// those of the same legs.
//
// Deterministic: one thread, fixed steps, derivative-free search from fixed
// starting points, so the same scenario and plan give the same report.
#pragma once

#include "env/rollout/grid.hpp"
#include "env/rollout/legs.hpp"
#include "env/rollout/plan_file.hpp"
#include "env/rollout/report.hpp"
#include "env/rollout/rollout_def.hpp"
#include "env/rollout/scenario.hpp"

namespace mrta::rollout {

// Throws mrta::Error naming the scenario for a plan with another number of
// routes than robots, or a def without time_step > 0, control_every >= 1,
// time_limit >= 0 and horizon > 0.
Report run_rollout(const Scenario& scenario, const RolloutPlan& plan, const RolloutDef& def = {});

}  // namespace mrta::rollout
