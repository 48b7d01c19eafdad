#include "env/knn_graph.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "env/error.hpp"

namespace mrta {

EdgeWeighting parse_edge_weighting(std::string_view name) {
  if (name == "binary") return EdgeWeighting::binary;
  if (name == "gaussian") return EdgeWeighting::gaussian;
  throw Error("unknown edge weighting '" + std::string(name) + "' (known: binary, gaussian)");
}

KnnGraph knn_graph(const Points& points, int kappa, EdgeWeighting weighting) {
  if (kappa < 1) throw Error("kappa must be at least 1 (got " + std::to_string(kappa) + ")");
  const int n = static_cast<int>(points.rows());
  const int k = std::min(kappa, n - 1);

  // Directed κ-NN edges (i -> j) with their lengths.
  std::vector<std::pair<int, int>> edges;
  std::vector<double> lengths;
  edges.reserve(static_cast<std::size_t>(n) * std::max(k, 0));
  std::vector<int> order;
  std::vector<double> dist(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) dist[j] = (points.row(i) - points.row(j)).squaredNorm();
    order.resize(n);
    std::iota(order.begin(), order.end(), 0);
    std::erase(order, i);
    std::partial_sort(order.begin(), order.begin() + k, order.end(),
                      [&](int a, int b) { return dist[a] < dist[b] || (dist[a] == dist[b] && a < b); });
    for (int r = 0; r < k; ++r) {
      edges.emplace_back(i, order[r]);
      lengths.push_back(std::sqrt(dist[order[r]]));
    }
  }

  double sigma = 0.0;
  if (weighting == EdgeWeighting::gaussian && !lengths.empty())
    sigma = std::accumulate(lengths.begin(), lengths.end(), 0.0) / static_cast<double>(lengths.size());
  auto weight = [&](double length) {
    // All κ-NN edges of zero length (every point duplicated): σ = 0, treat as binary.
    if (weighting == EdgeWeighting::binary || sigma == 0.0) return 1.0;
    return std::exp(-length * length / (2.0 * sigma * sigma));
  };

  // Symmetrise by union: an edge found from both ends keeps one weight (max is
  // the same value, since the weight depends on the length alone).
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(2 * edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const double w = weight(lengths[e]);
    triplets.emplace_back(edges[e].first, edges[e].second, w);
    triplets.emplace_back(edges[e].second, edges[e].first, w);
  }
  KnnGraph graph;
  graph.adjacency.resize(n, n);
  graph.adjacency.setFromTriplets(triplets.begin(), triplets.end(),
                                  [](double a, double b) { return std::max(a, b); });
  graph.degree = Eigen::VectorXd::Zero(n);
  for (int outer = 0; outer < graph.adjacency.outerSize(); ++outer)
    for (Eigen::SparseMatrix<double>::InnerIterator it(graph.adjacency, outer); it; ++it)
      graph.degree(it.row()) += it.value();
  return graph;
}

}  // namespace mrta
