#include "env/kmeans.hpp"

#include <limits>

#include "env/rng.hpp"

namespace mrta {

namespace {

struct Clustering {
  std::vector<int> labels;
  double inertia = std::numeric_limits<double>::infinity();
};

Clustering kmeans_once(const Eigen::MatrixXd& x, int k, Pcg64& rng, int max_iterations) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd centres(k, x.cols());
  // k-means++: each new centre drawn with probability proportional to D(x)².
  centres.row(0) = x.row(static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n))));
  Eigen::VectorXd nearest = (x.rowwise() - centres.row(0)).rowwise().squaredNorm();
  for (int c = 1; c < k; ++c) {
    const double total = nearest.sum();
    Eigen::Index pick = 0;
    if (total > 0) {
      double target = rng.uniform() * total;
      while (pick < n - 1 && (target -= nearest(pick)) >= 0) ++pick;
    } else {
      pick = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n)));  // all points coincide
    }
    centres.row(c) = x.row(pick);
    nearest = nearest.cwiseMin((x.rowwise() - centres.row(c)).rowwise().squaredNorm());
  }

  Clustering result;
  result.labels.assign(n, -1);
  Eigen::MatrixXd sums(k, x.cols());
  Eigen::VectorXi counts(k);
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    bool changed = false;
    result.inertia = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::Index best;
      result.inertia += (centres.rowwise() - x.row(i)).rowwise().squaredNorm().minCoeff(&best);
      if (result.labels[i] != best) {
        result.labels[i] = static_cast<int>(best);
        changed = true;
      }
    }
    if (!changed) break;
    sums.setZero();
    counts.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      sums.row(result.labels[i]) += x.row(i);
      ++counts(result.labels[i]);
    }
    // An emptied cluster keeps its old centre: the caller decides what an empty cluster means.
    for (int c = 0; c < k; ++c)
      if (counts(c) > 0) centres.row(c) = sums.row(c) / counts(c);
  }
  return result;
}

}  // namespace

std::vector<int> kmeans(const Eigen::MatrixXd& points, int k, std::uint64_t seed, int restarts, int max_iterations) {
  Pcg64 rng(seed);
  Clustering best;
  for (int r = 0; r < restarts; ++r) {
    Clustering run = kmeans_once(points, k, rng, max_iterations);
    if (run.inertia < best.inertia) best = std::move(run);
  }
  return best.labels;
}

}  // namespace mrta
