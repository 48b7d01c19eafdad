// The κ-nearest-neighbour graph of a waypoint set, the graph MinCut clusters
// (paper IV-E). Undirected: i~j when j is among i's κ nearest or i among j's.
// Weights are *similarities* (near neighbours weigh more): binary 1 by
// default, or a Gaussian kernel exp(-d²/(2σ²)) with σ the mean κ-NN edge length.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string_view>

#include "env/instance.hpp"

namespace mrta {

enum class EdgeWeighting { binary, gaussian };
EdgeWeighting parse_edge_weighting(std::string_view name);  // "binary" | "gaussian"

struct KnnGraph {
  Eigen::SparseMatrix<double> adjacency;  // A: N×N, symmetric, zero diagonal
  Eigen::VectorXd degree;                 // diagonal of D: row sums of A, length N
};

// points: N×2 (any units). kappa >= 1 (mrta::Error otherwise); kappa >= N-1
// links every pair. Ties in distance (duplicate waypoints) break by index, so
// the graph is a function of the input order alone.
KnnGraph knn_graph(const Points& points, int kappa = 4, EdgeWeighting weighting = EdgeWeighting::binary);

}  // namespace mrta
