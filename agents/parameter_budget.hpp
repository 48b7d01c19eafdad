// A cap on the parameters an agent may allocate while it is being built, so
// that a checkpoint's header (its options: hidden, layers, experts, ...) cannot
// make load_agent allocate more than the file can hold. Every layer that owns
// parameters (Linear, LayerNorm) claims them before allocating; outside a
// ParameterBudget, claims are free.
#pragma once

#include <cstdint>
#include <string>

namespace mrta {

class ParameterBudget {
 public:
  // While this object lives, layers built on this thread may claim at most
  // `scalars` parameters in all; one more is mrta::Error(message).
  ParameterBudget(std::uint64_t scalars, std::string message);
  ~ParameterBudget();
  ParameterBudget(const ParameterBudget&) = delete;
  ParameterBudget& operator=(const ParameterBudget&) = delete;

  void claim(std::uint64_t scalars);

 private:
  std::uint64_t left_;
  std::string message_;
  ParameterBudget* outer_;
};

// Claims `scalars` parameters from this thread's budget, if one is active.
void claim_parameters(std::uint64_t scalars);

}  // namespace mrta
