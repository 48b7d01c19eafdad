#include "agents/robot_seeds.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "env/kmeans.hpp"
#include "env/single_linkage.hpp"

namespace mrta {

namespace {
// As the kmeans allocator clusters (best of 4 starts), so that a fresh agent
// starts from the allocation it has to beat.
constexpr int kRestarts = 4;
constexpr int kIterations = 100;
constexpr std::uint64_t kSeed = 1;
constexpr double kMinSpread = 1e-6;  // s and v for coincident points or one waypoint per robot
}  // namespace

SeedFit robot_seeds(SeedMethod method, const Eigen::Ref<const RowMatrix>& points, Eigen::Ref<RowMatrix> tokens,
                    Eigen::Ref<RowMatrix> prior) {
  const Eigen::Index n = points.rows(), k_count = tokens.rows();
  tokens.setZero();
  if (n == 0 || k_count == 0) return {};
  const Eigen::MatrixXd xy = points.leftCols(2);
  const int k = static_cast<int>(k_count);
  const std::vector<int> labels =
      method == SeedMethod::kmeans ? kmeans(xy, k, kSeed, kRestarts, kIterations) : single_linkage(xy, k);
  const Eigen::RowVector2d middle = xy.colwise().mean();
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(k_count, 2);
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(k_count);
  for (Eigen::Index i = 0; i < n; ++i) {
    sums.row(labels[i]) += xy.row(i);
    counts(labels[i]) += 1;
  }
  Eigen::MatrixXd centres(k_count, 2);
  for (Eigen::Index c = 0; c < k_count; ++c) {
    centres.row(c) = counts(c) > 0 ? Eigen::RowVector2d(sums.row(c) / counts(c)) : middle;
    tokens(c, 0) = centres(c, 0);
    tokens(c, 1) = centres(c, 1);
    tokens(c, 2) = centres(c, 0) - middle.x();
    tokens(c, 3) = centres(c, 1) - middle.y();
    tokens(c, 4) = counts(c) / static_cast<double>(n);
  }
  prior.setOnes();
  double spread = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    prior(i, labels[i]) = 0.0;
    spread += (xy.row(i) - centres.row(labels[i])).squaredNorm();
  }
  const double s = std::max(spread / static_cast<double>(n), kMinSpread);
  const double v = std::max((xy.rowwise() - middle).rowwise().squaredNorm().mean(), kMinSpread);
  return {std::log(s / v)};
}

}  // namespace mrta
