#include "agents/kmeans_seeds.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "env/kmeans.hpp"

namespace mrta {

namespace {
// As the kmeans allocator clusters (best of 4 starts), so that a fresh agent
// starts from the allocation it has to beat.
constexpr int kRestarts = 4;
constexpr int kIterations = 50;
constexpr std::uint64_t kSeed = 1;
constexpr double kMinSpread = 1e-6;  // s for coincident points or one waypoint per robot
}  // namespace

SeedFit kmeans_seeds(const Eigen::Ref<const RowMatrix>& points, Eigen::Ref<RowMatrix> tokens,
                     Eigen::Ref<RowMatrix> prior) {
  const Eigen::Index n = points.rows(), k_count = tokens.rows();
  tokens.setZero();
  if (n == 0 || k_count == 0) return {};
  const Eigen::MatrixXd xy = points.leftCols(2);
  const std::vector<int> labels = kmeans(xy, static_cast<int>(k_count), kSeed, kRestarts, kIterations);
  const Eigen::RowVector2d middle = xy.colwise().mean();
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(k_count, 2);
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(k_count);
  for (Eigen::Index i = 0; i < n; ++i) {
    sums.row(labels[i]) += xy.row(i);
    counts(labels[i]) += 1;
  }
  Eigen::MatrixXd centres(k_count, 2);
  for (Eigen::Index k = 0; k < k_count; ++k) {
    centres.row(k) = counts(k) > 0 ? Eigen::RowVector2d(sums.row(k) / counts(k)) : middle;
    tokens(k, 0) = centres(k, 0);
    tokens(k, 1) = centres(k, 1);
    tokens(k, 2) = centres(k, 0) - middle.x();
    tokens(k, 3) = centres(k, 1) - middle.y();
    tokens(k, 4) = counts(k) / static_cast<double>(n);
  }
  double spread = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < k_count; ++k) prior(i, k) = (xy.row(i) - centres.row(k)).squaredNorm();
    const double nearest = prior.row(i).minCoeff();
    spread += nearest;
    // Relative to the nearest seed: 0 there, so the prior never pushes every
    // robot's logit of a waypoint into tanh's flat end at once.
    prior.row(i).array() -= nearest;
  }
  const double s = std::max(spread / static_cast<double>(n), kMinSpread);
  prior /= s;
  const double v = std::max((xy.rowwise() - middle).rowwise().squaredNorm().mean(), kMinSpread);
  return {std::log(s / v)};
}

}  // namespace mrta
