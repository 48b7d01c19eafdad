// Multi-head scaled dot-product attention within groups of rows:
//   queries xq: (M·Nq)×d, rows m·Nq..m·Nq+Nq−1 are the Nq query tokens of group m;
//   keys/values xkv: (M·Nk)×d, likewise Nk tokens per group (xkv = xq: self-attention).
//   Q = xq·Wq + bq, K = xkv·Wk + bk, V = xkv·Wv + bv
//   per group m and head h (columns h·d_h..(h+1)·d_h−1, d_h = d / heads):
//     P_mh = softmax_rows(Q_mh·K_mhᵀ / √d_h)               (Nq×Nk, rows sum to 1)
//     A_mh = P_mh·V_mh                                      (Nq×d_h)
//   y = A·Wo + bo                                           ((M·Nq)×d)
// Groups never mix: a token attends only to the tokens of its own group, so
// y is equivariant under permuting the query rows within a group and
// invariant under permuting the key/value rows. No residual and no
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

class MultiHeadAttention {
 public:
  // dim >= 1, heads >= 1, dim divisible by heads (the caller checks); draws Wq, Wk, Wv, Wo from rng, in that order.
  MultiHeadAttention(int dim, int heads, Pcg64& rng);

  int dim() const { return query_.inputs(); }
  int heads() const { return heads_; }

  // y = attention(xq -> xkv) for groups of `query_group` query rows and `key_group` key rows
  // (xq.rows() and xkv.rows() multiples of them, with the same number of groups; a group of 0
  // only with no rows). Keeps Q, K, V, P and A for backward; buffers are reused, so a
  // warmed-up call of the same shapes allocates nothing.
  void forward(const RowMatrix& xq, int query_group, const RowMatrix& xkv, int key_group, RowMatrix& y,
               WorkerPool* pool = nullptr);
  // Self-attention: forward(x, group, x, group, y).
  void forward(const RowMatrix& x, int group, RowMatrix& y, WorkerPool* pool = nullptr) {
    forward(x, group, x, group, y, pool);
  }

  // For dy, the loss gradient w.r.t. the last forward's y, at its inputs (the caller keeps them):
  // accumulates every parameter gradient and ADDS dL/dxq to dxq and dL/dxkv to dxkv (sized like
  // them; they may be one matrix for self-attention). Either may be dy: dy is read in full before
  // anything else changes.
  void backward(const RowMatrix& xq, const RowMatrix& xkv, const RowMatrix& dy, RowMatrix& dxq, RowMatrix& dxkv,
                WorkerPool* pool = nullptr);
  void backward(const RowMatrix& x, const RowMatrix& dy, RowMatrix& dx, WorkerPool* pool = nullptr) {
    backward(x, x, dy, dx, dx, pool);
  }

  // The last forward's attention probabilities: (M·heads·Nq)×Nk, block (m·heads+h) is P_mh.
  const RowMatrix& weights() const { return p_; }

  // "<prefix>.query", ".key", ".value", ".output", each ".weight" and ".bias".
  std::vector<ParamRef> parameters(const std::string& prefix);

 private:
  Linear query_, key_, value_, output_;
  int heads_;
  int query_group_ = 0, key_group_ = 0;
  RowMatrix q_, k_, v_, p_, a_;   // forward activations
  RowMatrix da_, dq_, dk_, dv_;   // gradients w.r.t. A, Q, K, V
  RowMatrix dp_;                  // (M·Nq)×Nk: per group m, dL/dP_mh then dL/dS_mh, one head at a time
};

}  // namespace mrta
