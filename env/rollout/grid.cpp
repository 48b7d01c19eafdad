#include "env/rollout/grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "env/error.hpp"

namespace mrta::rollout {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr int dc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int dr[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// Greedy string pulling: from each kept point, jump to the farthest later point in sight.
std::vector<Point> shorten(const OccupancyGrid& grid, const std::vector<Point>& raw) {
  if (raw.size() <= 2) return raw;
  std::vector<Point> out{raw.front()};
  std::size_t anchor = 0;
  while (anchor + 1 < raw.size()) {
    std::size_t next = anchor + 1;
    for (std::size_t j = raw.size() - 1; j > anchor + 1; --j)
      if (grid.line_of_sight(raw[anchor], raw[j])) {
        next = j;
        break;
      }
    out.push_back(raw[next]);
    anchor = next;
  }
  return out;
}
}  // namespace

OccupancyGrid::OccupancyGrid(const Scenario& scenario, const GridDef& def) : resolution_(def.resolution) {
  if (!(def.resolution > 0.0) || !std::isfinite(def.resolution))
    throw Error(scenario.name + ": grid resolution must be positive");
  const double c = std::ceil(scenario.width / def.resolution), r = std::ceil(scenario.height / def.resolution);
  if (c * r > 16e6)
    throw Error(fmt::format("{}: a {} m grid of the {} x {} m workspace has more than 16M cells", scenario.name,
                            def.resolution, scenario.width, scenario.height));
  cols_ = static_cast<int>(c);
  rows_ = static_cast<int>(r);
  blocked_.assign(static_cast<std::size_t>(cols_) * rows_, 0);
  const double inflate = scenario.robot.radius + def.margin;
  for (int row = 0; row < rows_; ++row)
    for (int col = 0; col < cols_; ++col) {
      const Point p = centre(col, row);
      blocked_[static_cast<std::size_t>(row) * cols_ + col] = scenario.clearance(p.x, p.y) < inflate;
    }
}

int OccupancyGrid::col_of(double x) const {
  return std::clamp(static_cast<int>(std::floor(x / resolution_)), 0, cols_ - 1);
}
int OccupancyGrid::row_of(double y) const {
  return std::clamp(static_cast<int>(std::floor(y / resolution_)), 0, rows_ - 1);
}

bool OccupancyGrid::line_of_sight(const Point& a, const Point& b) const {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * resolution_))));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    if (!free_at({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)})) return false;
  }
  return true;
}

int OccupancyGrid::nearest_free(int cell) const {
  std::vector<char> seen(blocked_.size(), 0);
  std::queue<int> queue;
  queue.push(cell);
  seen[static_cast<std::size_t>(cell)] = 1;
  while (!queue.empty()) {
    const int at = queue.front();
    queue.pop();
    if (!blocked_[static_cast<std::size_t>(at)]) return at;
    for (int d = 0; d < 4; ++d) {
      const int c = at % cols_ + dc[d], r = at / cols_ + dr[d];
      if (c < 0 || r < 0 || c >= cols_ || r >= rows_) continue;
      const int n = r * cols_ + c;
      if (!seen[static_cast<std::size_t>(n)]) {
        seen[static_cast<std::size_t>(n)] = 1;
        queue.push(n);
      }
    }
  }
  return -1;
}

std::vector<int> OccupancyGrid::search(int from, int to) const {
  const std::size_t cells = blocked_.size();
  std::vector<double> g(cells, inf);
  std::vector<int> parent(cells, -1);
  const int tc = to % cols_, tr = to / cols_;
  auto h = [&](int cell) {  // octile distance: admissible and consistent on this grid
    const double ax = std::abs(cell % cols_ - tc), ay = std::abs(cell / cols_ - tr);
    return resolution_ * (std::max(ax, ay) + (std::sqrt(2.0) - 1.0) * std::min(ax, ay));
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[static_cast<std::size_t>(from)] = 0.0;
  open.push({h(from), from});
  while (!open.empty()) {
    const auto [f, at] = open.top();
    open.pop();
    if (at == to) break;
    const double g_at = g[static_cast<std::size_t>(at)];
    if (f > g_at + h(at) + 1e-12) continue;  // a stale entry
    const int c = at % cols_, r = at / cols_;
    for (int d = 0; d < 8; ++d) {
      const int nc = c + dc[d], nr = r + dr[d];
      if (blocked(nc, nr)) continue;
      if (d >= 4 && (blocked(nc, r) || blocked(c, nr))) continue;  // no cutting a blocked corner
      const int n = nr * cols_ + nc;
      const double step = d >= 4 ? std::sqrt(2.0) * resolution_ : resolution_;
      if (g_at + step < g[static_cast<std::size_t>(n)]) {
        g[static_cast<std::size_t>(n)] = g_at + step;
        parent[static_cast<std::size_t>(n)] = at;
        open.push({g_at + step + h(n), n});
      }
    }
  }
  if (g[static_cast<std::size_t>(to)] == inf) return {};
  std::vector<int> cells_on_path;
  for (int at = to; at != -1; at = parent[static_cast<std::size_t>(at)]) cells_on_path.push_back(at);
  std::reverse(cells_on_path.begin(), cells_on_path.end());
  return cells_on_path;
}

std::optional<std::vector<Point>> OccupancyGrid::path(const Point& a, const Point& b) const {
  // An end in a blocked cell (a dock against a wall on a coarse grid) is left
  // or reached through its nearest free cell, the same one either way.
  const int start = nearest_free(cell_of(a)), goal = nearest_free(cell_of(b));
  if (start < 0 || goal < 0) return std::nullopt;
  const std::vector<int> cells = search(start, goal);
  if (cells.empty()) return std::nullopt;
  std::vector<Point> raw{a};
  for (std::size_t i = 0; i < cells.size(); ++i) {
    // A free end cell is represented by the exact point itself.
    if ((i == 0 && free_at(a)) || (i + 1 == cells.size() && free_at(b))) continue;
    raw.push_back(centre(cells[i] % cols_, cells[i] / cols_));
  }
  raw.push_back(b);
  return shorten(*this, raw);
}

double path_length(const std::vector<Point>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return length;
}

}  // namespace mrta::rollout
