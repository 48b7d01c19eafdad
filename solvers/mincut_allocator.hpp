// "mincut": the paper's MinCut clustering term Rc = Rcc + Rco (eq. 11-13)
// minimised directly over a soft assignment, with no policy network: what the
// clustering reward alone would make of an instance. On the N' allocatable
// waypoints (a shared depot left out, its label -1):
//   G  N'×N'  κ-NN graph of the unit-square waypoints, the environment's defaults
//             (κ = 4, binary weights; EnvDef::kappa / EnvDef::weighting)
//   Z  N'×K   logits, the NLopt parameters; P = row-wise softmax(Z)
//   min_Z Rc(P) with nlopt::LD_LBFGS, gradient dRc/dP (env/mincut.hpp) chained
//             through the softmax; kMinCutRestarts runs from small seeded random
//             logits (smoothed over G, see the .cpp for why), the lowest relaxed Rc kept
//   labels    argmax of P per waypoint, then enforce_min_per_robot.
// Rc is unitless (Rcc in [-1, 0], Rco in [0, √2)). Work per allocation is
// bounded: kMinCutRestarts × (at most kMinCutMaxEvaluations evaluations of
// O(|E|·K + N'·K²) plus at most kMinCutMaxSmoothingSteps of O(|E|·K)); measured
// ~15 ms at N' = 100, K = 3 and 0.7 s at N' = 2000 on one core. Deterministic
// for a seed (L-BFGS itself draws no random numbers).
#pragma once

#include <Eigen/Core>

#include "env/knn_graph.hpp"
#include "env/mincut.hpp"
#include "solvers/allocator.hpp"

namespace mrta {

inline constexpr int kMinCutKappa = 4;                                     // == EnvDef{}.kappa (tested)
inline constexpr EdgeWeighting kMinCutWeighting = EdgeWeighting::binary;   // == EnvDef{}.weighting (tested)
inline constexpr int kMinCutRestarts = 8;            // seeded starting points; lowest relaxed Rc kept
inline constexpr int kMinCutMaxEvaluations = 1000;   // loss+gradient evaluations per restart
inline constexpr double kMinCutRelativeTolerance = 1e-9;  // NLopt ftol_rel: stop when Rc stops moving
inline constexpr double kMinCutInitialScale = 0.1;   // RMS of the initial logits (near-uniform P)
inline constexpr double kMinCutSmoothingPerRegion = 1.0;  // random-walk steps on the initial noise, per N'/K
inline constexpr int kMinCutMaxSmoothingSteps = 2000;      // cap on those steps (each O(|E|·K))
inline constexpr int kMinCutLbfgsMemory = 10;        // L-BFGS stored correction pairs

class MinCutAllocator final : public Allocator {
 public:
  std::string_view name() const override { return "mincut"; }
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) override;
};

// Rc of P = softmax(logits) (row-wise), logits N×K over the graph's N
// vertices. If `gradient` is given it is resized to N×K and receives dRc/dZ:
// dRc/dZ_ik = P_ik (G_ik - Σ_l P_il G_il) with G = dRc/dP.
MinCutTerms softmax_mincut_loss(const KnnGraph& graph, const Eigen::MatrixXd& logits,
                                Eigen::MatrixXd* gradient = nullptr);

// Labels in [0, k) for the N rows of `points` (N×2, unit square): the
// optimisation above, argmax per row, no min-size repair (the allocator adds it).
std::vector<int> mincut_clustering(const Points& points, int k, std::uint64_t seed);

}  // namespace mrta
