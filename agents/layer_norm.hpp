// Layer norm over each row's d entries: y = (x − mean) / √(var + ε) ⊙ gain + bias.
// Shapes: x, y R×d; gain, bias 1×d (start at 1 and 0). Rows are independent,
// so both passes run in row chunks; the gain and bias gradients sum over all
// rows per column block (row_tasks.hpp): the same bits on any pool.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "agents/parameter.hpp"
#include "env/batch.hpp"
#include "env/parallel.hpp"

namespace mrta {

class LayerNorm {
 public:
  explicit LayerNorm(int dim);

  // y = norm(x); keeps x̂ for backward. y may not be x.
  void forward(const RowMatrix& x, RowMatrix& y, WorkerPool* pool);
  // Accumulates the gain and bias gradients for dy at the last forward and ADDS dL/dx to dx.
  // dx = (g − mean(g) − x̂·mean(g ⊙ x̂)) / √(var + ε), g = dy ⊙ gain.
  void backward(const RowMatrix& dy, RowMatrix& dx, WorkerPool* pool);

  // "<prefix>.gain" and "<prefix>.bias".
  std::vector<ParamRef> parameters(const std::string& prefix);

  static constexpr double epsilon = 1e-5;
  RowMatrix gain, bias, gain_grad, bias_grad;  // 1×d each

 private:
  RowMatrix normed_, g_;            // x̂ of the last forward; backward scratch
  Eigen::ArrayXd mean_, inv_std_, g_mean_, gx_mean_;  // per row
};

}  // namespace mrta
