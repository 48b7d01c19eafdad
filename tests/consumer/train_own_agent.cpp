// Registers an agent of its own (one linear layer on the waypoint features,
// with a bias per robot) and trains it for a few steps: mrta used as a library.
#include <iostream>

#include "agents/linear.hpp"
#include "agents/registry.hpp"
#include "learners/trainer.hpp"

class Own final : public mrta::Agent {
 public:
  Own(const mrta::AgentDims& dims, const mrta::AgentOptions& options, std::uint64_t seed)
      : Agent("own", dims, options), layer_(dims.features, dims.robots) {
    mrta::Pcg64 rng(seed);
    layer_.init_xavier(rng);
    add_parameters(layer_.parameters("own"));
  }

 private:
  void forward_impl(const mrta::Batch& obs, mrta::Batch& logits) override { layer_.forward(obs.data, logits.data); }
  void backward_impl(const mrta::Batch& obs, const mrta::Batch& d) override { layer_.gradient(obs.data, d.data); }
  mrta::Linear layer_;
};

int main(int argc, char** argv) {
  static const mrta::AgentSpec own{"own", "a linear layer, registered from outside", {}, &mrta::construct_agent<Own>};
  mrta::register_agent(own);
  mrta::TrainDef def;
  def.agent = "own";
  def.waypoints = 20;
  def.steps = 5;
  def.batch = 8;
  def.validation_size = 8;
  mrta::Trainer trainer(def);
  trainer.run(argc > 1 ? argv[1] : "own-run", false, nullptr);
  std::cout << "own agent: step " << trainer.step() << ", validation cost " << *trainer.metrics().back().validation_cost
            << ", kmeans " << trainer.kmeans().mean_cost << "\n";
}
