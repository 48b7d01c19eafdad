#include "solvers/spectral_allocator.hpp"

#include <Eigen/Eigenvalues>
#include <string>

#include "env/error.hpp"
#include "env/knn_graph.hpp"
#include "solvers/kmeans_allocator.hpp"

namespace mrta {

namespace {

// Connected components of the graph's undirected adjacency, by depth-first search.
int component_count(const Eigen::SparseMatrix<double>& adjacency) {
  const Eigen::Index n = adjacency.rows();
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::vector<Eigen::Index> stack;
  int components = 0;
  for (Eigen::Index start = 0; start < n; ++start) {
    if (seen[start]) continue;
    ++components;
    seen[start] = 1;
    stack.push_back(start);
    while (!stack.empty()) {
      const Eigen::Index i = stack.back();
      stack.pop_back();
      // Symmetric adjacency: column i lists i's neighbours.
      for (Eigen::SparseMatrix<double>::InnerIterator it(adjacency, i); it; ++it)
        if (!seen[it.row()]) {
          seen[it.row()] = 1;
          stack.push_back(it.row());
        }
    }
  }
  return components;
}

}  // namespace

Eigen::MatrixXd spectral_embedding(const Points& points, int k) {
  const auto n = static_cast<int>(points.rows());
  if (n < 2 || k < 1 || k > n)
    throw Error("spectral embedding: needs 2 <= n and 1 <= k <= n (got n = " + std::to_string(n) +
                ", k = " + std::to_string(k) + ")");
  if (n > kSpectralMaxWaypoints)
    throw Error("spectral: " + std::to_string(n) + " waypoints exceed the limit of " +
                std::to_string(kSpectralMaxWaypoints) +
                " (its dense eigensolver is O(N^3) time, O(N^2) memory); use kmeans or mincut");

  // Binary weights: the paper's 10-NNG "has no tuning parameters", and the
  // same kind of similarity graph as the environment's Rc, so spectral
  // minimises a normalised cut of the graph Rc is scored on. The κ-NN
  // structure already makes the graph local; a Gaussian kernel would add a
  // bandwidth to choose for little gain.
  const KnnGraph graph = knn_graph(points, kSpectralNeighbours, EdgeWeighting::binary);
  Eigen::MatrixXd w = Eigen::MatrixXd(graph.adjacency);
  if (component_count(graph.adjacency) > 1) {
    // With more components than k, the zero eigenvalue's eigenspace is larger
    // than k and the solver returns an arbitrary k-dimensional part of it, in
    // which some components can get all-zero rows (no direction to normalise).
    // A weak uniform link makes the graph connected: the constant vector D^{1/2}1
    // is then the only null vector (every row gets a non-zero first coordinate),
    // the components' indicators follow at eigenvalues O(bridge·N'), far below
    // any within-component cut, so components are still separated first.
    w.array() += kSpectralBridgeWeight;
    w.diagonal().setZero();
  }
  // Every vertex has at least one κ-NN edge (n >= 2), so every degree is > 0.
  const Eigen::VectorXd inv_sqrt_degree = w.rowwise().sum().cwiseSqrt().cwiseInverse();
  Eigen::MatrixXd laplacian = -(inv_sqrt_degree.asDiagonal() * w * inv_sqrt_degree.asDiagonal());
  laplacian.diagonal().array() += 1.0;

  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(laplacian);
  if (solver.info() != Eigen::Success) throw Error("spectral: the eigensolver did not converge");
  // Eigenvalues come in increasing order: the first k columns are the ones we want.
  Eigen::MatrixXd u = solver.eigenvectors().leftCols(k);
  // NJW's row normalisation puts each waypoint on the unit sphere, so k-means
  // sees directions (which cluster a point belongs to), not degree-scaled lengths.
  for (Eigen::Index i = 0; i < u.rows(); ++i) {
    const double norm = u.row(i).norm();
    if (norm > 0.0) u.row(i) /= norm;
  }
  return u;
}

std::vector<int> spectral_clustering(const Points& points, int k, std::uint64_t seed) {
  const auto n = static_cast<int>(points.rows());
  if (k == 1 || n <= 1) return std::vector<int>(static_cast<std::size_t>(n), 0);
  // n <= κ+1: the κ-NN graph is complete, L has one (n-1)-fold eigenvalue and
  // its eigenvectors are an arbitrary basis; only the coordinates have geometry.
  if (n <= kSpectralNeighbours + 1) return kmeans(points, k, seed);
  return kmeans(spectral_embedding(points, k), k, seed, kSpectralKMeansRestarts);
}

std::vector<int> SpectralAllocator::allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) {
  return allocate_by_clustering(points, problem, [&](const Points& x) { return spectral_clustering(x, problem.robots, seed); });
}

}  // namespace mrta
