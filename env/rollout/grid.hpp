// The occupancy grid of a scenario and paths on it. A cell is blocked when its
// centre is closer than the robot's footprint radius (plus a margin) to an
// obstacle or a workspace wall, so a free cell is a safe place for the robot's
// centre. Paths are 8-connected A* (no corner cutting), then shortened by line
// of sight on the grid, so on an empty map a path is the straight segment.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "env/distance.hpp"
#include "env/parallel.hpp"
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
  int cell_of(const Point& p) const { return row_of(p.y) * cols_ + col_of(p.x); }  // row-major index
  // The free cell nearest to `cell` (itself if free), by 4-connected BFS; -1 when the grid has no free cell.
  int nearest_free(int cell) const;

  // The shortest 8-connected path from a to b through free cells, shortened by
  // line of sight, as points from a to b (metres). An end in a blocked cell
  // (a robot docked close to a wall on a coarse grid) is left or reached by
  // its nearest free cell. nullopt when no path exists.
  std::optional<std::vector<Point>> path(const Point& a, const Point& b) const;

 private:
  std::vector<int> search(int from, int to) const;  // A* over cell indices; empty when unreachable

  int cols_ = 0, rows_ = 0;
  double resolution_ = 0.05;
  std::vector<char> blocked_;  // row-major rows_ × cols_
};

// Length of a polyline, m.
double path_length(const std::vector<Point>& path);

// Obstacle-aware distances (`--distance grid`) between the scenario's nodes,
// numbered as DistanceMatrix numbers them: waypoints 0..N-1, then (with_starts)
// robot k's start at N+k. Entry i-j is the length of the path a robot is sent
// along (path(), string-pulled A*), the shorter of the two directions, never
// below the Euclidean distance. One A* per pair: meant for tens of nodes.
// Throws mrta::Error "<source>: no path on the <r> m grid between <a> and <b>".
DistanceMatrix grid_distances(const Scenario& scenario, const OccupancyGrid& grid, bool with_starts,
                              const std::string& source);

// Grid distances for many nodes (a map's site pool): one Dijkstra per node
// over the free cells with the 32 moves of at most 3 cells each way (none
// crossing a blocked cell), so in open space a path is at most 1.31 % longer
// than the straight line (8 moves: 8.2 %); nodes in line of sight of each
// other get their straight-line distance. Near obstacles fewer moves fit: on
// the shipped warehouse the entries are within 3.7 % of grid_distances'
// (mean 1.3 %; tests/env/rollout/test_grid_distances.cpp). Entry i-j is
// the shorter direction, never below the Euclidean distance; a node in a
// blocked cell is left and reached by its nearest free cell, as path() does. The
// Dijkstras run on `workers` when given, with the same result. Unreachable
// pairs: the mrta::Error above, naming the nodes by label(i).
// `progress`, when set, is told (done, total) as each node's field is finished:
// one call at a time, from whichever thread finished it.
using DistanceProgress = std::function<void(int done, int total)>;
DistanceMatrix field_distances(const OccupancyGrid& grid, const std::vector<Point>& nodes,
                               const std::function<std::string(int)>& label, const std::string& source,
                               WorkerPool* workers = nullptr, const DistanceProgress& progress = {});

}  // namespace mrta::rollout
