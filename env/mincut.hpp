// The MinCut clustering term Rc = Rcc + Rco of the paper (eq. 11-13), per
// instance, on a soft assignment S (N×K, each row a probability vector):
//   Rcc = -Tr(SᵀAS) / Tr(SᵀDS)                  (cut: in [-1, 0], -1 = no edge cut)
//   Rco = || SᵀS/||SᵀS||_F - I_K/√K ||_F          (orthogonality: 0 = equal-size crisp clusters)
// and its gradient dRc/dS. Lower is better for both terms.
#pragma once

#include <Eigen/Core>

#include "env/knn_graph.hpp"

namespace mrta {

struct MinCutTerms {
  double cut = 0.0;            // Rcc
  double orthogonality = 0.0;  // Rco
  double total() const { return cut + orthogonality; }
};

// graph: over the N rows of `assignment` (N×K). A graph with no edges has Rcc = 0.
// If `gradient` is given it is resized to N×K and receives dRc/dS; where Rco's
// norm is 0 (a perfectly balanced crisp S) its subgradient 0 is used.
MinCutTerms mincut_loss(const KnnGraph& graph, const Eigen::MatrixXd& assignment,
                        Eigen::MatrixXd* gradient = nullptr);

}  // namespace mrta
