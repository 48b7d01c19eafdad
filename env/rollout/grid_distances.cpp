// Obstacle-aware distance matrices on the occupancy grid: the driven path
// lengths for a scenario's nodes, Dijkstra fields for many nodes (grid.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <queue>

#include "env/error.hpp"
#include "env/rollout/grid.hpp"

namespace mrta::rollout {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// A move (dc, dr) from a cell and the cells the straight segment between the
// two centres touches on the way, which must all be free (so a move never
// cuts a blocked corner): the 32 primitive steps with |dc|, |dr| <= 3.
struct Move {
  int dc = 0, dr = 0;
  double cells = 0.0;                   // length in cell sides
  std::vector<std::pair<int, int>> via;  // offsets of the cells passed, ends excluded
};

// Whether the segment (x0, y0)-(x1, y1) meets the closed box (Liang-Barsky, grown by 1e-9 for touching corners).
bool touches(double x0, double y0, double x1, double y1, double bx0, double by0, double bx1, double by1) {
  constexpr double eps = 1e-9;
  const double p[4] = {-(x1 - x0), x1 - x0, -(y1 - y0), y1 - y0};
  const double q[4] = {x0 - (bx0 - eps), (bx1 + eps) - x0, y0 - (by0 - eps), (by1 + eps) - y0};
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
    } else if (p[k] < 0.0) {
      t0 = std::max(t0, q[k] / p[k]);
    } else {
      t1 = std::min(t1, q[k] / p[k]);
    }
  }
  return t0 <= t1;
}

const std::vector<Move>& moves() {
  static const std::vector<Move> table = [] {
    std::vector<Move> out;
    for (int dc = -3; dc <= 3; ++dc)
      for (int dr = -3; dr <= 3; ++dr) {
        if (std::gcd(dc, dr) != 1) continue;  // (0, 0), and the repeats of shorter moves
        Move m{dc, dr, std::hypot(dc, dr), {}};
        for (int c = std::min(0, dc); c <= std::max(0, dc); ++c)
          for (int r = std::min(0, dr); r <= std::max(0, dr); ++r)
            if (!(c == 0 && r == 0) && !(c == dc && r == dr) && touches(0.5, 0.5, dc + 0.5, dr + 0.5, c, r, c + 1, r + 1))
              m.via.emplace_back(c, r);
        out.push_back(std::move(m));
      }
    return out;
  }();
  return table;
}

// Path length from `from` to the centre of every cell (inf where unreachable), metres.
std::vector<double> distance_field(const OccupancyGrid& grid, const Point& from) {
  const int cols = grid.cols();
  std::vector<double> field(static_cast<std::size_t>(cols) * grid.rows(), inf);
  const int start = grid.nearest_free(grid.cell_of(from));
  if (start < 0) return field;
  const Point centre = grid.centre(start % cols, start / cols);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  field[static_cast<std::size_t>(start)] = std::hypot(centre.x - from.x, centre.y - from.y);
  open.push({field[static_cast<std::size_t>(start)], start});
  while (!open.empty()) {
    const auto [d, at] = open.top();
    open.pop();
    if (d > field[static_cast<std::size_t>(at)]) continue;  // a stale entry
    const int c = at % cols, r = at / cols;
    for (const Move& m : moves()) {
      const int nc = c + m.dc, nr = r + m.dr;
      if (grid.blocked(nc, nr)) continue;
      bool clear = true;
      for (const auto& [vc, vr] : m.via) clear &= !grid.blocked(c + vc, r + vr);
      if (!clear) continue;
      const int next = nr * cols + nc;
      const double step = d + m.cells * grid.resolution();
      if (step < field[static_cast<std::size_t>(next)]) {
        field[static_cast<std::size_t>(next)] = step;
        open.push({step, next});
      }
    }
  }
  return field;
}

[[noreturn]] void no_path(const std::string& source, const OccupancyGrid& grid, const std::string& a,
                          const std::string& b) {
  throw Error(fmt::format("{}: no path on the {} m grid between {} and {}", source, grid.resolution(), a, b));
}

}  // namespace

DistanceMatrix field_distances(const OccupancyGrid& grid, const std::vector<Point>& nodes,
                               const std::function<std::string(int)>& label, const std::string& source,
                               WorkerPool* workers, const DistanceProgress& progress) {
  const int n = static_cast<int>(nodes.size());
  std::mutex progress_mutex;
  int done = 0;
  const auto at = [n](int i, int j) { return static_cast<std::size_t>(i) * n + j; };
  // A node's entry cell: its own, or for a node in a blocked cell (a dock
  // against a wall on a coarse grid) the nearest free one, by which its
  // field also leaves; -1 on a grid without a free cell.
  std::vector<int> entry(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) entry[static_cast<std::size_t>(j)] = grid.nearest_free(grid.cell_of(nodes[static_cast<std::size_t>(j)]));
  // directed(i, j): from node i's field to node j's point, through j's entry cell.
  std::vector<double> directed(static_cast<std::size_t>(n) * n, inf);
  auto row = [&](int i, int) {
    const std::vector<double> field = distance_field(grid, nodes[static_cast<std::size_t>(i)]);
    for (int j = 0; j < n; ++j) {
      const Point& p = nodes[static_cast<std::size_t>(j)];
      const int cell = entry[static_cast<std::size_t>(j)];
      if (cell < 0) continue;
      const Point centre = grid.centre(cell % grid.cols(), cell / grid.cols());
      directed[at(i, j)] = field[static_cast<std::size_t>(cell)] + std::hypot(p.x - centre.x, p.y - centre.y);
    }
    if (progress) {
      const std::lock_guard lock(progress_mutex);
      progress(++done, n);
    }
  };
  if (workers)
    workers->run(n, row);
  else
    for (int i = 0; i < n; ++i) row(i, 0);

  std::vector<double> d(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Point &a = nodes[static_cast<std::size_t>(i)], &b = nodes[static_cast<std::size_t>(j)];
      const double straight = std::hypot(b.x - a.x, b.y - a.y);
      double best = std::min(directed[at(i, j)], directed[at(j, i)]);
      if (best == inf) no_path(source, grid, label(i), label(j));
      // In sight: the straight segment is free, and no grid path is shorter.
      if (grid.line_of_sight(a, b)) best = straight;
      d[at(i, j)] = d[at(j, i)] = std::max(best, straight);
    }
  return DistanceMatrix::from_entries(n, std::move(d), source);
}

DistanceMatrix grid_distances(const Scenario& scenario, const OccupancyGrid& grid, bool with_starts,
                              const std::string& source) {
  std::vector<Point> nodes;
  for (const auto& w : scenario.waypoints) nodes.push_back({w.x, w.y});
  if (with_starts)
    for (const auto& s : scenario.starts) nodes.push_back({s.x, s.y});
  const int n = static_cast<int>(nodes.size()), waypoints = static_cast<int>(scenario.waypoints.size());
  auto label = [&](int i) {
    return i < waypoints ? fmt::format("waypoint {}", i) : fmt::format("robot {}'s start", i - waypoints);
  };
  std::vector<double> d(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      // Either direction may string-pull a little better; both are paths a robot can drive.
      double best = inf;
      for (const auto& [from, to] : {std::pair{i, j}, std::pair{j, i}})
        if (auto p = grid.path(nodes[static_cast<std::size_t>(from)], nodes[static_cast<std::size_t>(to)]))
          best = std::min(best, path_length(*p));
      if (best == inf) no_path(source, grid, label(i), label(j));
      d[static_cast<std::size_t>(i) * n + j] = d[static_cast<std::size_t>(j) * n + i] = best;
    }
  return DistanceMatrix::from_entries(n, std::move(d), source);
}

}  // namespace mrta::rollout
