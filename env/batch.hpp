// A batch of per-waypoint rows with its shape: M instances × N waypoints × C
// channels (features F for observations, robots K for logits/probabilities).
// Stored as an (M·N)×C matrix, row m·N+n for waypoint n of instance m, so a
// per-waypoint network is one matrix product and instance m is one block.
#pragma once

#include <Eigen/Core>

namespace mrta {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Batch {
  int m = 0;       // instances
  int n = 0;       // waypoints per instance
  int c = 0;       // channels per waypoint
  RowMatrix data;  // (m·n)×c

  Batch() = default;
  Batch(int instances, int waypoints, int channels)
      : m(instances), n(waypoints), c(channels), data(RowMatrix::Zero(instances * waypoints, channels)) {}

  auto instance(int i) { return data.middleRows(static_cast<Eigen::Index>(i) * n, n); }
  auto instance(int i) const { return data.middleRows(static_cast<Eigen::Index>(i) * n, n); }
};

// Labels of an allocation: M×N, row m holds instance m's robot per waypoint.
using Labels = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace mrta
