#include "solvers/mincut_allocator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

#include "env/rng.hpp"

namespace mrta {

MinCutTerms softmax_mincut_loss(const KnnGraph& graph, const Eigen::MatrixXd& logits, Eigen::MatrixXd* gradient) {
  // Subtracting each row's maximum keeps exp() finite however large the logits grow.
  Eigen::MatrixXd p = (logits.colwise() - logits.rowwise().maxCoeff()).array().exp().matrix();
  p.array().colwise() /= p.rowwise().sum().array();
  if (!gradient) return mincut_loss(graph, p);

  Eigen::MatrixXd dp;
  const MinCutTerms terms = mincut_loss(graph, p, &dp);
  // Softmax Jacobian per row: dP_k/dZ_l = P_k (δ_kl - P_l), so
  // dRc/dZ_l = P_l (G_l - Σ_k P_k G_k).
  const Eigen::VectorXd mean_g = (p.array() * dp.array()).rowwise().sum();
  *gradient = (p.array() * (dp.colwise() - mean_g).array()).matrix();
  return terms;
}

namespace {

// What the NLopt callback needs, and the best point it has seen: L-BFGS can
// stop with roundoff_limited or a line-search failure, and the best point is
// what we keep either way.
struct LogitObjective {
  const KnnGraph* graph = nullptr;
  Eigen::Index n = 0, k = 0;
  Eigen::MatrixXd logits, gradient;
  double best_value = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
};

double logit_objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto& o = *static_cast<LogitObjective*>(data);
  o.logits = Eigen::Map<const Eigen::MatrixXd>(x.data(), o.n, o.k);  // column-major N×K
  const double value = softmax_mincut_loss(*o.graph, o.logits, grad.empty() ? nullptr : &o.gradient).total();
  if (!grad.empty()) Eigen::Map<Eigen::MatrixXd>(grad.data(), o.n, o.k) = o.gradient;
  if (value < o.best_value) {
    o.best_value = value;
    o.best_x = x;
  }
  return value;
}

// Small random logits, smoothed over the graph: P starts near uniform.
// Exactly zero logits are a stationary point (every robot looks the same, so
// dRc/dZ = 0); the noise breaks that symmetry. Independent noise per waypoint
// is a poor start, though (measured on uniform N = 100, K = 3: mean Rc about
// -0.76, worse than k-means' -0.81): L-BFGS saturates the softmax within a few steps
// and locks in a balanced patchwork of small regions, a crisp local optimum
// with many cut edges. Near the uniform point Rcc grows with the Laplacian
// quadratic form of the deviation, so smooth deviations are the cheap ones;
// diffusing the noise with the lazy random walk (D+I)^{-1}(A+I) keeps mostly
// the graph's low-frequency modes, and the optimiser then refines a few large
// regions (measured: -0.92, better than k-means on each of 20 seeds). Diffusion never crosses between components, so
// separate components start, and stay, apart.
std::vector<double> initial_logits(const KnnGraph& graph, int k, std::uint64_t seed) {
  const Eigen::Index n = graph.adjacency.rows();
  Pcg64 rng(seed);
  Eigen::MatrixXd z(n, k);
  for (Eigen::Index i = 0; i < z.size(); ++i) z.data()[i] = rng.normal();
  const Eigen::VectorXd inv_lazy_degree = (graph.degree.array() + 1.0).inverse().matrix();
  // A walk of t steps reaches ~√t hops, an area of O(t) waypoints of a 2-D graph; t ~ N'/K
  // keeps features about the size of one robot's region (measured best of
  // t = {0.5, 1, 1.5, 3}·N'/K on uniform N = 50..200, K = 2..5).
  const double steps_wanted = kMinCutSmoothingPerRegion * static_cast<double>(n) / k;
  const int steps = std::clamp(static_cast<int>(std::lround(steps_wanted)), 1, kMinCutMaxSmoothingSteps);
  for (int step = 0; step < steps; ++step) z = inv_lazy_degree.asDiagonal() * (graph.adjacency * z + z);
  // Long diffusion drifts each column towards a constant, i.e. a global bias
  // towards one robot; only the differences between waypoints should remain.
  z.rowwise() -= z.colwise().mean();
  const double rms = std::sqrt(z.squaredNorm() / static_cast<double>(z.size()));
  if (rms > 0.0) z *= kMinCutInitialScale / rms;
  return std::vector<double>(z.data(), z.data() + z.size());
}

}  // namespace

std::vector<int> mincut_clustering(const Points& points, int k, std::uint64_t seed) {
  const Eigen::Index n = points.rows();
  if (k == 1 || n <= 1) return std::vector<int>(static_cast<std::size_t>(n), 0);
  const KnnGraph graph = knn_graph(points, kMinCutKappa, kMinCutWeighting);
  const auto dims = static_cast<unsigned>(n * k);  // NLopt's x: Z column-major

  Eigen::MatrixXd best_logits = Eigen::MatrixXd::Zero(n, k);
  double best_value = std::numeric_limits<double>::infinity();
  for (int restart = 0; restart < kMinCutRestarts; ++restart) {
    LogitObjective o;
    o.graph = &graph;
    o.n = n;
    o.k = k;
    std::vector<double> x = initial_logits(graph, k, derive_seed(seed, static_cast<std::uint64_t>(restart)));

    nlopt::opt opt(nlopt::LD_LBFGS, dims);
    opt.set_min_objective(logit_objective, &o);
    opt.set_maxeval(kMinCutMaxEvaluations);
    opt.set_ftol_rel(kMinCutRelativeTolerance);
    opt.set_vector_storage(kMinCutLbfgsMemory);
    double value = 0.0;
    try {
      opt.optimize(x, value);
    } catch (const std::runtime_error&) {
      // roundoff_limited or a failed line search: progress so far is in o.best_x.
    }
    if (!o.best_x.empty() && o.best_value < best_value) {
      best_value = o.best_value;
      best_logits = Eigen::Map<const Eigen::MatrixXd>(o.best_x.data(), n, k);
    }
  }

  // argmax of softmax == argmax of the logits; ties go to the lower robot index.
  std::vector<int> labels(static_cast<std::size_t>(n), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Index best;
    best_logits.row(i).maxCoeff(&best);
    labels[i] = static_cast<int>(best);
  }
  return labels;
}

std::vector<int> MinCutAllocator::allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) {
  return allocate_by_clustering(points, problem, [&](const Points& x) { return mincut_clustering(x, problem.robots, seed); });
}

}  // namespace mrta
