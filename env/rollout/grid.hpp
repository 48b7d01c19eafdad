// The occupancy grid of a scenario and paths on it. A cell is blocked when its
// centre is closer than the robot's footprint radius (plus a margin) to an
// obstacle or a workspace wall, so a free cell is a safe place for the robot's
// centre. Paths are 8-connected A* (no corner cutting), then shortened by line
// of sight on the grid, so on an empty map a path is the straight segment.
#pragma once

#include <optional>
#include <vector>

#include "env/distance.hpp"
#include "env/rollout/scenario.hpp"

namespace mrta::rollout {

struct Point {
  double x = 0.0, y = 0.0;  // m
};

struct GridDef {
  double resolution = 0.05;  // m per cell side
  double margin = 0.02;      // m of clearance beyond the footprint radius
};

class OccupancyGrid {
 public:
  // O(cells × obstacles). Throws mrta::Error if the grid would exceed 16M cells or resolution <= 0.
  OccupancyGrid(const Scenario& scenario, const GridDef& def = {});

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double resolution() const { return resolution_; }
  bool blocked(int c, int r) const {
    return c < 0 || r < 0 || c >= cols_ || r >= rows_ || blocked_[static_cast<std::size_t>(r) * cols_ + c];
  }
  int col_of(double x) const;  // clamped into the grid
  int row_of(double y) const;
  Point centre(int c, int r) const { return {(c + 0.5) * resolution_, (r + 0.5) * resolution_}; }
  bool free_at(const Point& p) const { return !blocked(col_of(p.x), row_of(p.y)); }
  // Every cell the segment a-b passes near (sampled at a quarter cell) is free.
  bool line_of_sight(const Point& a, const Point& b) const;

  // The shortest 8-connected path from a to b through free cells, shortened by
  // line of sight, as points from a to b (metres). A start in a blocked cell
  // (a robot docked close to a wall) leaves by the nearest free cell. nullopt
  // when b's cell is blocked or no path exists.
  std::optional<std::vector<Point>> path(const Point& a, const Point& b) const;

 private:
  std::vector<int> search(int from, int to) const;  // A* over cell indices; empty when unreachable
  int nearest_free(int cell) const;                   // BFS; -1 when the grid has no free cell

  int cols_ = 0, rows_ = 0;
  double resolution_ = 0.05;
  std::vector<char> blocked_;  // row-major rows_ × cols_
};

// Length of a polyline, m.
double path_length(const std::vector<Point>& path);

// Obstacle-aware distances (`--distance grid`): nodes are the scenario's
// waypoints 0..N-1, then (with_starts) robot k's start at N+k, as
// DistanceMatrix numbers them. Entry i-j is the shorter of the two shortened
// grid path lengths; never below the Euclidean distance. Throws mrta::Error
// naming `source` and the pair when a node cannot be reached from another.
DistanceMatrix grid_distances(const Scenario& scenario, const OccupancyGrid& grid, bool with_starts,
                              const std::string& source);

}  // namespace mrta::rollout
