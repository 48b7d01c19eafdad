#include "agents/agent.hpp"

#include <utility>

#include "env/error.hpp"

namespace mrta {

namespace {

std::string shape(const Batch& b) {
  return "(" + std::to_string(b.m) + ", " + std::to_string(b.n) + ", " + std::to_string(b.c) + ")";
}

bool consistent(const Batch& b) {
  return b.m >= 0 && b.n >= 0 && b.data.rows() == static_cast<Eigen::Index>(b.m) * b.n && b.data.cols() == b.c;
}

}  // namespace

Agent::Agent(std::string name, AgentDims dims, AgentOptions options)
    : name_(std::move(name)), dims_(dims), options_(std::move(options)) {}

const Batch& Agent::forward(const Batch& obs) {
  if (!consistent(obs))
    throw Error("agent '" + name_ + "': observation of shape " + shape(obs) + " holds a " +
                std::to_string(obs.data.rows()) + "×" + std::to_string(obs.data.cols()) + " matrix");
  if (obs.c != dims_.features)
    throw Error("agent '" + name_ + "': observation has " + std::to_string(obs.c) +
                " features per waypoint, this agent takes " + std::to_string(dims_.features));
  input_ = obs;  // same shape as last time: copies into the existing storage
  if (logits_.m != obs.m || logits_.n != obs.n || logits_.c != dims_.robots) logits_ = Batch(obs.m, obs.n, dims_.robots);
  forward_impl(input_, logits_);
  has_forward_ = true;
  return logits_;
}

void Agent::backward(const Batch& dlogits) {
  if (!has_forward_) throw Error("agent '" + name_ + "': backward called before forward");
  if (!consistent(dlogits) || dlogits.m != logits_.m || dlogits.n != logits_.n || dlogits.c != logits_.c)
    throw Error("agent '" + name_ + "': logit gradient of shape " + shape(dlogits) + " for logits of shape " +
                shape(logits_));
  backward_impl(input_, dlogits);
}

std::size_t Agent::parameter_count() const {
  std::size_t count = 0;
  for (const ParamRef& p : params_) count += static_cast<std::size_t>(p.value->size());
  return count;
}

void Agent::zero_grad() {
  for (const ParamRef& p : params_) p.grad->setZero();
}

void Agent::add_parameters(std::vector<ParamRef> refs) {
  for (ParamRef& ref : refs) params_.push_back(std::move(ref));
}

}  // namespace mrta
