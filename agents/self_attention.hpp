// Multi-head scaled dot-product self-attention within groups of rows:
//   x: (M·N)×d, rows m·N..m·N+N−1 are the N tokens of group (instance) m.
//   Q = x·Wq + bq, K = x·Wk + bk, V = x·Wv + bv            (each (M·N)×d)
//   per group m and head h (columns h·d_h..(h+1)·d_h−1, d_h = d / heads):
//     P_mh = softmax_rows(Q_mh·K_mhᵀ / √d_h)               (N×N, rows sum to 1)
//     A_mh = P_mh·V_mh                                      (N×d_h)
//   y = A·Wo + bo                                           ((M·N)×d)
// Groups never mix: a token attends only to the tokens of its own group, so
// y is equivariant under permuting the rows within a group. No residual and no
// normalisation here; the caller adds them. Q, K, V, O get Xavier init.
// (bk has gradient 0: softmax is blind to the constant q·bk it adds to a row.)
// Work is cut into fixed tasks (the projections by row_tasks.hpp, attention
// one group per task), run on `pool` when given: the bits never depend on it.
#pragma once

#include <string>
#include <vector>

#include "agents/linear.hpp"
#include "agents/parameter.hpp"
#include "env/batch.hpp"
#include "env/rng.hpp"

namespace mrta {

class SelfAttention {
 public:
  // dim >= 1, heads >= 1, dim divisible by heads (the caller checks); draws Wq, Wk, Wv, Wo from rng, in that order.
  SelfAttention(int dim, int heads, Pcg64& rng);

  int dim() const { return query_.inputs(); }
  int heads() const { return heads_; }

  // y = attention(x) for groups of `group` rows (x.rows() a multiple of it; group 0 only with no rows).
  // Keeps Q, K, V, P and A for backward; buffers are reused, so a warmed-up call of the same shape allocates nothing.
  void forward(const RowMatrix& x, int group, RowMatrix& y, WorkerPool* pool = nullptr);
  // For dy, the loss gradient w.r.t. the last forward's y, at its input x (the caller keeps x):
  // accumulates every parameter gradient and ADDS dL/dx to dx (sized like x), so a residual
  // connection is dx = dy followed by this call. dx may be dy: dy is read in full before dx changes.
  void backward(const RowMatrix& x, const RowMatrix& dy, RowMatrix& dx, WorkerPool* pool = nullptr);

  // The last forward's attention probabilities: (M·heads·N)×N, block (m·heads+h) is P_mh.
  const RowMatrix& weights() const { return p_; }

  // "<prefix>.query", ".key", ".value", ".output", each ".weight" and ".bias".
  std::vector<ParamRef> parameters(const std::string& prefix);

 private:
  Linear query_, key_, value_, output_;
  int heads_;
  int group_ = 0;
  RowMatrix q_, k_, v_, p_, a_;   // forward activations
  RowMatrix da_, dq_, dk_, dv_;   // gradients w.r.t. A, Q, K, V
  RowMatrix dp_;                  // (M·N)×N: per group m, dL/dP_mh then dL/dS_mh, one head at a time
};

}  // namespace mrta
