#include "agents/parameter_budget.hpp"

#include "env/error.hpp"

namespace mrta {

namespace {
thread_local ParameterBudget* active = nullptr;
}  // namespace

ParameterBudget::ParameterBudget(std::uint64_t scalars, std::string message)
    : left_(scalars), message_(std::move(message)), outer_(active) {
  active = this;
}

ParameterBudget::~ParameterBudget() { active = outer_; }

void ParameterBudget::claim(std::uint64_t scalars) {
  if (scalars > left_) throw Error(message_);
  left_ -= scalars;
}

void claim_parameters(std::uint64_t scalars) {
  if (active) active->claim(scalars);
}

}  // namespace mrta
