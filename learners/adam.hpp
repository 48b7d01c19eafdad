// Adam (Kingma & Ba 2015) over an agent's parameters, with optional clipping
// of the global gradient norm first. Defaults: lr 0.01, β 0.9/0.999 (issue 3).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "agents/parameter.hpp"

namespace mrta {

struct AdamDef {
  double lr = 0.01;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
  double clip_norm = 1.0;  // global L2 norm the gradients are scaled down to; <= 0 = no clipping
};

class Adam {
 public:
  Adam(std::span<const ParamRef> parameters, AdamDef def);

  // One update from the parameters' current gradients. Returns the global
  // gradient norm before clipping.
  double step();

  std::int64_t steps() const { return t_; }
  // The rate of the next steps (a schedule sets it before each step).
  void set_learning_rate(double lr) { def_.lr = lr; }
  double learning_rate() const { return def_.lr; }
  // Moment estimates, one matrix per parameter, for checkpoints.
  std::vector<RowMatrix>& first_moments() { return m_; }
  std::vector<RowMatrix>& second_moments() { return v_; }
  void set_steps(std::int64_t t) { t_ = t; }

 private:
  std::vector<ParamRef> parameters_;
  AdamDef def_;
  std::vector<RowMatrix> m_, v_;
  std::int64_t t_ = 0;
};

}  // namespace mrta
