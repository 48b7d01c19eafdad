// Single-linkage clustering: the Euclidean minimum spanning tree of the points
// without its k − 1 longest edges. Its parts are what min-sum with free depots
// rewards: a tight blob is one part however many robots there are, and on
// evenly spread points the longest edges cut off outliers, leaving one long
// tour and a few short ones (the shape route-to-route search finds). Behind the
// "single-link" allocator and the `fleet` agent's seeds=single-link.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace mrta {

// Labels in [0, k) for the n rows of `points` (n×d), the parts numbered in the
// order of their first point. Prim's algorithm on the complete graph: O(n²)
// time, O(n) memory. Equal edges are cut in order of their later endpoint, so
// duplicates and ties give the same labels every time. k > n: every point is a
// part of its own and labels n..k−1 go unused; k < 1: mrta::Error.
std::vector<int> single_linkage(const Eigen::MatrixXd& points, int k);

}  // namespace mrta
