#include <gtest/gtest.h>

#include <cmath>

#include "env/generators.hpp"
#include "env/mincut.hpp"
#include "env/rng.hpp"

namespace mrta {

namespace {
// Random soft assignment: each row a softmax of Gaussian logits.
Eigen::MatrixXd random_assignment(int n, int k, std::uint64_t seed) {
  Pcg64 rng(seed);
  Eigen::MatrixXd s(n, k);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < k; ++c) s(i, c) = std::exp(1.5 * rng.normal());
    s.row(i) /= s.row(i).sum();
  }
  return s;
}
}  // namespace

TEST(MinCut, GradientMatchesFiniteDifferences) {
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const int n = 12 + static_cast<int>(seed), k = 2 + static_cast<int>(seed % 4);
    const KnnGraph g = knn_graph(uniform_instance(n, seed).waypoints, 4,
                                 seed % 2 ? EdgeWeighting::gaussian : EdgeWeighting::binary);
    Eigen::MatrixXd s = random_assignment(n, k, seed + 100);
    Eigen::MatrixXd grad;
    mincut_loss(g, s, &grad);
    const double h = 1e-6;
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < k; ++c) {
        const double keep = s(i, c);
        s(i, c) = keep + h;
        const double up = mincut_loss(g, s).total();
        s(i, c) = keep - h;
        const double down = mincut_loss(g, s).total();
        s(i, c) = keep;
        EXPECT_NEAR(grad(i, c), (up - down) / (2 * h), 1e-6) << "seed " << seed << " at (" << i << ", " << c << ")";
      }
  }
}

TEST(MinCut, TermsAreInTheirRanges) {
  const KnnGraph g = knn_graph(uniform_instance(30, 4).waypoints, 4);
  const Eigen::MatrixXd s = random_assignment(30, 3, 5);
  const MinCutTerms t = mincut_loss(g, s);
  EXPECT_GE(t.cut, -1.0);
  EXPECT_LE(t.cut, 0.0);
  EXPECT_GE(t.orthogonality, 0.0);
  EXPECT_LE(t.orthogonality, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(t.total(), t.cut + t.orthogonality);
}

TEST(MinCut, SpatialClustersScoreBetterThanInterleavedLabels) {
  // Two well-separated blobs: labelling by blob cuts no edge; alternating labels cut many.
  Points p(20, 2);
  for (int i = 0; i < 20; ++i) p.row(i) << (i < 10 ? 0.0 : 10.0) + 0.01 * i, 0.02 * (i % 10);
  const KnnGraph g = knn_graph(p, 3);
  Eigen::MatrixXd by_blob = Eigen::MatrixXd::Zero(20, 2), alternating = Eigen::MatrixXd::Zero(20, 2);
  for (int i = 0; i < 20; ++i) {
    by_blob(i, i < 10 ? 0 : 1) = 1;
    alternating(i, i % 2) = 1;
  }
  const MinCutTerms good = mincut_loss(g, by_blob), bad = mincut_loss(g, alternating);
  EXPECT_DOUBLE_EQ(good.cut, -1.0);
  EXPECT_NEAR(good.orthogonality, 0.0, 1e-12);  // equal, crisp clusters are orthogonal
  EXPECT_LT(good.total(), bad.total());
}

TEST(MinCut, OrthogonalityPenalisesOneClusterTakingAll) {
  const KnnGraph g = knn_graph(uniform_instance(15, 2).waypoints, 4);
  Eigen::MatrixXd all_one = Eigen::MatrixXd::Zero(15, 3);
  all_one.col(0).setOnes();
  const MinCutTerms t = mincut_loss(g, all_one);
  EXPECT_DOUBLE_EQ(t.cut, -1.0);  // nothing is cut...
  EXPECT_NEAR(t.orthogonality, std::sqrt(2.0 - 2.0 / std::sqrt(3.0)), 1e-12);  // ...but it is degenerate
}

TEST(MinCut, GradientDescentLowersTheLoss) {
  // The sign check: a small step against the gradient must lower Rc.
  const KnnGraph g = knn_graph(uniform_instance(25, 9).waypoints, 4);
  Eigen::MatrixXd s = random_assignment(25, 3, 10);
  Eigen::MatrixXd grad;
  const double before = mincut_loss(g, s, &grad).total();
  s -= 1e-3 * grad;
  EXPECT_LT(mincut_loss(g, s).total(), before);
}

TEST(MinCut, GraphWithoutEdgesHasZeroCutTerm) {
  Points p(1, 2);
  p << 0, 0;
  Eigen::MatrixXd s(1, 2);
  s << 0.3, 0.7;
  Eigen::MatrixXd grad;
  const MinCutTerms t = mincut_loss(knn_graph(p, 2), s, &grad);
  EXPECT_EQ(t.cut, 0.0);
  EXPECT_TRUE(grad.allFinite());
}

}  // namespace mrta
