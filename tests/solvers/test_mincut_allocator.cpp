#include <gtest/gtest.h>

#include <algorithm>

#include "allocator_testing.hpp"
#include "env/generators.hpp"
#include "env/knn_graph.hpp"
#include "env/mincut.hpp"
#include "env/rng.hpp"
#include "env/task_allocation_env.hpp"
#include "solvers/allocator.hpp"
#include "solvers/mincut_allocator.hpp"

namespace mrta {

using test::Blobs;
using test::counts_of;
using test::make_blobs;
using test::same_partition;

namespace {

// Rc of a crisp allocation on the allocatable waypoints, as the environment
// scores it without probabilities (one-hot S, κ-NN graph of its defaults).
double crisp_rc(const Points& points, const ProblemDef& problem, const std::vector<int>& labels) {
  std::vector<int> rows;
  for (int i = 0; i < points.rows(); ++i)
    if (labels[i] >= 0) rows.push_back(i);
  Points x(static_cast<Eigen::Index>(rows.size()), 2);
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), problem.robots);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    x.row(static_cast<Eigen::Index>(r)) = points.row(rows[r]);
    s(static_cast<Eigen::Index>(r), labels[rows[r]]) = 1.0;
  }
  const EnvDef defaults;
  return mincut_loss(knn_graph(x, defaults.kappa, defaults.weighting), s).total();
}

}  // namespace

TEST(MinCutAllocator, IsRegisteredByName) {
  const auto names = allocator_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "mincut"), names.end());
  EXPECT_EQ(make_allocator("mincut")->name(), "mincut");
}

TEST(MinCutAllocator, UsesTheEnvironmentsGraphDefaults) {
  const EnvDef defaults;
  EXPECT_EQ(kMinCutKappa, defaults.kappa);
  EXPECT_EQ(kMinCutWeighting, defaults.weighting);
}

TEST(MinCutAllocator, LogitGradientMatchesCentralDifferences) {
  // Repeated over random graphs, logits and K, in the binary and Gaussian weightings.
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const int n = 25, k = 2 + static_cast<int>(seed % 3);
    const Points p = uniform_instance(n, seed).waypoints;
    const KnnGraph graph = knn_graph(p, 4, seed % 2 ? EdgeWeighting::gaussian : EdgeWeighting::binary);
    Pcg64 rng(derive_seed(99, seed));
    Eigen::MatrixXd z(n, k);
    for (Eigen::Index i = 0; i < z.size(); ++i) z.data()[i] = 1.5 * rng.normal();

    Eigen::MatrixXd gradient;
    const double value = softmax_mincut_loss(graph, z, &gradient).total();
    ASSERT_EQ(gradient.rows(), n);
    ASSERT_EQ(gradient.cols(), k);
    EXPECT_DOUBLE_EQ(value, softmax_mincut_loss(graph, z).total());
    const double h = 1e-6;
    double worst = 0.0;
    for (Eigen::Index i = 0; i < z.size(); ++i) {
      Eigen::MatrixXd plus = z, minus = z;
      plus.data()[i] += h;
      minus.data()[i] -= h;
      const double numeric =
          (softmax_mincut_loss(graph, plus).total() - softmax_mincut_loss(graph, minus).total()) / (2 * h);
      worst = std::max(worst, std::abs(numeric - gradient.data()[i]));
    }
    EXPECT_LT(worst, 1e-7 * std::max(1.0, gradient.cwiseAbs().maxCoeff())) << "seed " << seed;
    // Softmax is invariant to adding a constant per row, so each gradient row sums to 0.
    EXPECT_LT(gradient.rowwise().sum().cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(MinCutAllocator, SoftmaxLossAgreesWithMincutLossOnTheProbabilities) {
  const Points p = uniform_instance(20, 3).waypoints;
  const KnnGraph graph = knn_graph(p, 4);
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(20, 3);
  z.col(1).setConstant(std::log(2.0));  // P rows = (1/4, 1/2, 1/4)
  Eigen::MatrixXd s(20, 3);
  s.col(0).setConstant(0.25);
  s.col(1).setConstant(0.5);
  s.col(2).setConstant(0.25);
  EXPECT_NEAR(softmax_mincut_loss(graph, z).total(), mincut_loss(graph, s).total(), 1e-12);
}

TEST(MinCutAllocator, RecoversWellSeparatedBlobsExactly) {
  const std::vector<Eigen::RowVector2d> centres = {{0.2, 0.2}, {0.8, 0.3}, {0.45, 0.85}};
  ProblemDef problem;
  problem.robots = 3;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const Blobs b = make_blobs(centres, 30, 0.03, seed);
    const auto labels = MinCutAllocator().allocate(b.points, problem, seed);
    EXPECT_TRUE(same_partition(labels, b.truth)) << "seed " << seed;
    // Three separate 4-NN components, one per robot, equal sizes: Rcc = -1, Rco = 0.
    EXPECT_NEAR(crisp_rc(b.points, problem, labels), -1.0, 1e-9) << "seed " << seed;
  }
}

TEST(MinCutAllocator, FinalRcBeatsKMeansOnUniformInstances) {
  // Not a theorem (L-BFGS finds a local optimum), a measurement: on uniform
  // N = 30..200, K = 2..5, 20 seeds each, mincut's Rc was lower than k-means'
  // on 238 of 240 instances (the two exceptions by < 0.02, N <= 50, K = 5);
  // at N = 100, K = 3 on all 20, by 0.14 on average.
  ProblemDef problem;
  problem.robots = 3;
  double gap = 0.0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const Points p = uniform_instance(100, seed).waypoints;
    const double mincut = crisp_rc(p, problem, MinCutAllocator().allocate(p, problem, seed));
    const double kmeans = crisp_rc(p, problem, make_allocator("kmeans")->allocate(p, problem, seed));
    EXPECT_LT(mincut, kmeans) << "seed " << seed;
    gap += kmeans - mincut;
  }
  EXPECT_GT(gap / 5, 0.05);
}

TEST(MinCutAllocator, DegenerateInputsGiveValidAllocations) {
  ProblemDef problem;
  problem.robots = 3;
  // N == K.
  auto labels = MinCutAllocator().allocate(uniform_instance(3, 1).waypoints, problem, 0);
  EXPECT_EQ(counts_of(labels, 3), (std::vector<int>{1, 1, 1}));
  // Every point identical.
  problem.min_per_robot = 3;
  labels = MinCutAllocator().allocate(Points::Constant(12, 2, 0.3), problem, 0);
  auto counts = counts_of(labels, 3);
  EXPECT_GE(*std::min_element(counts.begin(), counts.end()), 3);
  EXPECT_EQ(counts[0] + counts[1] + counts[2], 12);
  // One robot; a single waypoint.
  problem.robots = 1;
  problem.min_per_robot = 1;
  EXPECT_EQ(MinCutAllocator().allocate(uniform_instance(1, 0).waypoints, problem, 0), std::vector<int>{0});
  labels = MinCutAllocator().allocate(uniform_instance(9, 0).waypoints, problem, 0);
  EXPECT_EQ(labels, std::vector<int>(9, 0));
}

}  // namespace mrta
