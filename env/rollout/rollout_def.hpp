// The settings of a fleet rollout (env/rollout/rollout.hpp), Box2D-style: a
// definition struct with documented defaults and units.
#pragma once

#include "env/rollout/grid.hpp"

namespace mrta::rollout {

struct RolloutDef {
  double time_step = 0.05;            // s, one Box2D step
  int control_every = 2;              // Box2D steps per control decision (10 Hz)
  double time_limit = 0.0;            // s of simulated time; 0: 120 s + 3 × the longest robot's legs, straight, at top speed
  double position_tolerance = 0.1;    // m, a waypoint is reached within this distance
  double heading_tolerance = 0.05;    // rad, required headings are met within this
  double horizon = 1.5;               // s, the local planner's look-ahead
  double lookahead = 0.6;             // m, the carrot's distance along the global path
  double stall_time = 30.0;           // s without getting 0.05 m closer: the leg is abandoned
  double yield_time = 5.0;            // s without progress: stop giving way to robots of higher index
  GridDef grid{0.1, 0.02};            // the global planner's grid
  int optimiser_evaluations = 40;     // COBYLA's budget per decision
};

}  // namespace mrta::rollout
