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

bool empty(const Batch& b) { return b.m == 0 || b.n == 0; }

}  // namespace

Agent::Agent(std::string name, AgentDims dims, AgentOptions options)
    : name_(std::move(name)), dims_(dims), options_(std::move(options)) {}

WaypointLayout Agent::waypoint_layout() const {
  const auto it = options_.find("features");
  return it == options_.end() ? WaypointLayout::xy : parse_waypoint_layout(it->second);
}

const Batch& Agent::forward(const Batch& obs) {
  if (any_robots())
    throw Error("agent '" + name_ + "' takes any number of robots: give it robot tokens (M, K, G) to say how many");
  // No tokens: an empty (M, K, 0) batch only carries K.
  if (robots_.m != obs.m || robots_.n != dims_.robots || robots_.c != 0) robots_ = Batch(obs.m, dims_.robots, 0);
  return forward_checked(obs);
}

const Batch& Agent::forward(const Batch& obs, const Batch& robots) {
  if (!consistent(robots) || robots.m != obs.m)
    throw Error("agent '" + name_ + "': robot tokens of shape " + shape(robots) + " for an observation of shape " +
                shape(obs));
  if (!any_robots() && robots.n != dims_.robots)
    throw Error("agent '" + name_ + "' allocates to " + std::to_string(dims_.robots) + " robots, the problem has " +
                std::to_string(robots.n));
  if (robots.n < 1) throw Error("agent '" + name_ + "': robot tokens for no robot");
  if (dims_.robot_features > 0 && robots.c != dims_.robot_features)
    throw Error("agent '" + name_ + "': robot tokens have " + std::to_string(robots.c) +
                " features, this agent reads " + std::to_string(dims_.robot_features));
  robots_ = robots;  // same shape as last time: copies into the existing storage
  return forward_checked(obs);
}

const Batch& Agent::forward_checked(const Batch& obs) {
  if (!consistent(obs))
    throw Error("agent '" + name_ + "': observation of shape " + shape(obs) + " holds a " +
                std::to_string(obs.data.rows()) + "×" + std::to_string(obs.data.cols()) + " matrix");
  if (obs.c != dims_.features)
    throw Error("agent '" + name_ + "': observation has " + std::to_string(obs.c) +
                " features per waypoint, this agent takes " + std::to_string(dims_.features));
  input_ = obs;  // same shape as last time: copies into the existing storage
  const int k = robots_.n;
  if (logits_.m != obs.m || logits_.n != obs.n || logits_.c != k) logits_ = Batch(obs.m, obs.n, k);
  // An empty batch (M = 0 or N = 0) has empty logits; its layers never see it,
  // as Eigen's reductions over 0-row blocks offset null pointers.
  if (!empty(obs)) forward_impl(input_, logits_);
  has_forward_ = true;
  return logits_;
}

void Agent::backward(const Batch& dlogits) {
  if (!has_forward_) throw Error("agent '" + name_ + "': backward called before forward");
  if (!consistent(dlogits) || dlogits.m != logits_.m || dlogits.n != logits_.n || dlogits.c != logits_.c)
    throw Error("agent '" + name_ + "': logit gradient of shape " + shape(dlogits) + " for logits of shape " +
                shape(logits_));
  if (!empty(dlogits)) backward_impl(input_, dlogits);  // an empty batch has no gradient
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
