#include "solvers/allocator.hpp"

#include <functional>
#include <limits>
#include <map>

#include "env/error.hpp"
#include "env/rng.hpp"
#include "solvers/exact_mtsp.hpp"
#include "solvers/kmeans_allocator.hpp"
#include "solvers/mincut_allocator.hpp"
#include "solvers/random_allocator.hpp"
#include "solvers/spectral_allocator.hpp"
#include "solvers/search_allocator.hpp"
#include "solvers/single_link_allocator.hpp"

namespace mrta {

namespace {
struct Factory {
  std::string_view summary;  // one line for `mrta allocators`
  std::function<std::unique_ptr<Allocator>()> make;
};
const std::map<std::string, Factory, std::less<>>& registry() {
  static const std::map<std::string, Factory, std::less<>> factories = {
      {"exact-mtsp", {"the exact optimum by dynamic programming, at most 16 waypoints",
                      [] { return std::make_unique<ExactMtspAllocator>(); }}},
      {"kmeans", {"Lloyd's k-means with k-means++ seeding on the unit-square coordinates",
                  [] { return std::make_unique<KMeansAllocator>(); }}},
      {"mincut", {"the relaxed MinCut loss Rc minimised directly by L-BFGS",
                  [] { return std::make_unique<MinCutAllocator>(); }}},
      {"random", {"uniform labels, redrawn until every robot has min_per_robot",
                  [] { return std::make_unique<RandomAllocator>(); }}},
      {"spectral", {"spectral clustering of the 10-nearest-neighbour graph (the paper's ablation)",
                    [] { return std::make_unique<SpectralAllocator>(); }}},
      {"search", {"k-means, then route-to-route local search over whole plans: the reference solver",
                  [] { return std::make_unique<SearchAllocator>(); }}},
      {"single-link", {"the minimum spanning tree without its K-1 longest edges (for min-sum with free depots)",
                       [] { return std::make_unique<SingleLinkAllocator>(); }}},
  };
  return factories;
}
}  // namespace

std::vector<std::vector<int>> Allocator::candidates(const Points& points, const ProblemDef& problem,
                                                   std::uint64_t seed, int count) {
  std::vector<std::vector<int>> result;
  for (int i = 0; i < count; ++i) result.push_back(allocate(points, problem, derive_seed(seed, static_cast<std::uint64_t>(i))));
  return result;
}

std::optional<Plan> Allocator::plan(const Points&, const DistanceMatrix&, const ProblemDef&, std::uint64_t) {
  return std::nullopt;
}

std::vector<int> PlanningAllocator::allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) {
  if (problem.depot == DepotKind::starts)
    throw Error("allocator '" + std::string(name()) +
                "' plans on the robots' starts, which an allocation of waypoints alone does not have; use mrta solve");
  const auto plan = this->plan(points, DistanceMatrix(points), problem, seed);
  return labels_of(*plan, static_cast<int>(points.rows()));
}

std::vector<int> labels_of(const Plan& plan, int waypoints) {
  std::vector<int> labels(static_cast<std::size_t>(waypoints), -1);
  for (std::size_t robot = 0; robot < plan.routes.size(); ++robot)
    for (int stop : plan.routes[robot]) labels[static_cast<std::size_t>(stop)] = static_cast<int>(robot);
  return labels;
}

std::unique_ptr<Allocator> make_allocator(std::string_view name) {
  const auto& factories = registry();
  if (auto it = factories.find(name); it != factories.end()) return it->second.make();
  std::string known;
  for (const auto& [key, _] : factories) known += (known.empty() ? "" : ", ") + key;
  throw Error("unknown allocator '" + std::string(name) + "' (known: " + known + ")");
}

std::string_view allocator_summary(std::string_view name) {
  const auto& factories = registry();
  const auto it = factories.find(name);
  return it == factories.end() ? std::string_view() : it->second.summary;
}

std::vector<std::string> allocator_names() {
  std::vector<std::string> names;
  for (const auto& [key, _] : registry()) names.push_back(key);
  return names;
}

std::vector<int> allocate_by_clustering(const Points& points, const ProblemDef& problem,
                                        const std::function<std::vector<int>(const Points& allocatable)>& cluster) {
  std::vector<int> rows;  // allocatable waypoints: all but a shared depot
  for (int i = 0; i < points.rows(); ++i)
    if (!(problem.depot == DepotKind::shared && i == problem.depot_index)) rows.push_back(i);
  Points x(static_cast<Eigen::Index>(rows.size()), 2);
  for (std::size_t r = 0; r < rows.size(); ++r) x.row(static_cast<Eigen::Index>(r)) = points.row(rows[r]);
  const std::vector<int> clusters = cluster(x);
  std::vector<int> labels(static_cast<std::size_t>(points.rows()), -1);
  for (std::size_t r = 0; r < rows.size(); ++r) labels[static_cast<std::size_t>(rows[r])] = clusters[r];
  enforce_min_per_robot(points, problem, labels);
  return labels;
}

void enforce_min_per_robot(const Points& points, const ProblemDef& problem, std::vector<int>& labels) {
  const int k = problem.robots, need = problem.min_per_robot;
  int allocatable_count = 0;
  for (int label : labels) allocatable_count += label >= 0;
  if (static_cast<long long>(k) * need > allocatable_count)
    throw Error("min_per_robot " + std::to_string(need) + " needs " + std::to_string(static_cast<long long>(k) * need) +
                " allocatable waypoints for " + std::to_string(k) + " robots, the instance has " +
                std::to_string(allocatable_count));

  std::vector<int> counts(k, 0);
  for (int label : labels)
    if (label >= 0) ++counts[label];
  auto centroid = [&](int robot) {
    Eigen::RowVector2d sum = Eigen::RowVector2d::Zero();
    for (std::size_t i = 0; i < labels.size(); ++i)
      if (labels[i] == robot) sum += points.row(i);
    return Eigen::RowVector2d(sum / std::max(1, counts[robot]));
  };

  for (int robot = 0; robot < k; ++robot) {
    while (counts[robot] < need) {
      const bool empty = counts[robot] == 0;
      const Eigen::RowVector2d target = centroid(robot);
      std::vector<Eigen::RowVector2d> donor_centroids(k);
      for (int r = 0; r < k; ++r)
        if (empty && counts[r] > need) donor_centroids[r] = centroid(r);
      int best = -1;
      double best_score = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < labels.size(); ++i) {
        const int donor = labels[i];
        if (donor < 0 || donor == robot || counts[donor] <= need) continue;
        // Empty: take the donor's worst-fitting waypoint; otherwise the one nearest our centroid.
        const double score = empty ? (points.row(i) - donor_centroids[donor]).squaredNorm()
                                   : -(points.row(i) - target).squaredNorm();
        if (score > best_score) {
          best_score = score;
          best = static_cast<int>(i);
        }
      }
      --counts[labels[best]];
      labels[best] = robot;
      ++counts[robot];
    }
  }
}

}  // namespace mrta
