#include "learners/adam.hpp"

#include <cmath>

namespace mrta {

Adam::Adam(std::span<const ParamRef> parameters, AdamDef def)
    : parameters_(parameters.begin(), parameters.end()), def_(def) {
  for (const auto& p : parameters_) {
    m_.push_back(RowMatrix::Zero(p.value->rows(), p.value->cols()));
    v_.push_back(RowMatrix::Zero(p.value->rows(), p.value->cols()));
  }
}

double Adam::step() {
  double squared = 0.0;
  for (const auto& p : parameters_) squared += p.grad->squaredNorm();
  const double norm = std::sqrt(squared);
  const double scale = def_.clip_norm > 0.0 && norm > def_.clip_norm ? def_.clip_norm / norm : 1.0;

  ++t_;
  const double correction1 = 1.0 - std::pow(def_.beta1, static_cast<double>(t_));
  const double correction2 = 1.0 - std::pow(def_.beta2, static_cast<double>(t_));
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    const auto g = (*parameters_[i].grad * scale).array();
    m_[i].array() = def_.beta1 * m_[i].array() + (1.0 - def_.beta1) * g;
    v_[i].array() = def_.beta2 * v_[i].array() + (1.0 - def_.beta2) * g.square();
    parameters_[i].value->array() -=
        def_.lr * (m_[i].array() / correction1) / ((v_[i].array() / correction2).sqrt() + def_.eps);
  }
  return norm;
}

}  // namespace mrta
