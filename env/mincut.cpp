#include "env/mincut.hpp"

#include <cmath>

namespace mrta {

MinCutTerms mincut_loss(const KnnGraph& graph, const Eigen::MatrixXd& assignment, Eigen::MatrixXd* gradient) {
  const Eigen::MatrixXd& s = assignment;
  const Eigen::Index k = s.cols();
  MinCutTerms terms;

  const Eigen::MatrixXd as = graph.adjacency * s;          // N×K
  const Eigen::MatrixXd ds = graph.degree.asDiagonal() * s;  // N×K
  const double trace_a = (s.array() * as.array()).sum();   // Tr(SᵀAS)
  const double trace_d = (s.array() * ds.array()).sum();   // Tr(SᵀDS)
  if (trace_d > 0.0) terms.cut = -trace_a / trace_d;

  const Eigen::MatrixXd gram = s.transpose() * s;           // P = SᵀS, K×K
  const double gram_norm = gram.norm();
  Eigen::MatrixXd residual = Eigen::MatrixXd::Zero(k, k);   // E = P/||P|| - I/√K
  if (gram_norm > 0.0) {
    residual = gram / gram_norm - Eigen::MatrixXd::Identity(k, k) / std::sqrt(static_cast<double>(k));
    terms.orthogonality = residual.norm();
  }

  if (gradient) {
    gradient->setZero(s.rows(), k);
    if (trace_d > 0.0)  // d(-a/d)/dS = -(2AS)/d + a·(2DS)/d², A and D symmetric
      *gradient += (-2.0 / trace_d) * as + (2.0 * trace_a / (trace_d * trace_d)) * ds;
    if (terms.orthogonality > 0.0) {
      // dRco/dQ = E/||E|| with Q = P/||P||; through the normalisation,
      // dRco/dP = (G - (G:P) P/||P||²)/||P||; then dP/dS gives S(G_P + G_Pᵀ) = 2 S G_P.
      const Eigen::MatrixXd g = residual / terms.orthogonality;
      const double g_dot_p = (g.array() * gram.array()).sum();
      const Eigen::MatrixXd g_p = (g - (g_dot_p / (gram_norm * gram_norm)) * gram) / gram_norm;
      *gradient += 2.0 * s * g_p;
    }
  }
  return terms;
}

}  // namespace mrta
