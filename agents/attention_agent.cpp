// `attention`: a transformer encoder over the waypoints of each instance, so a
// waypoint's allocation can depend on where the others are. Per instance (the
// N waypoints of one instance attend to each other; instances never mix):
//   h_0 = x·We + be                                    embed, F -> dim
//   for each of `layers` encoder layers:
//     h' = h + MHSA(n(h))                              heads, scaled dot-product (agents/multi_head_attention.hpp)
//     h  = h' + W2·relu(W1·n(h') + b1) + b2            per-waypoint feed-forward, dim -> ff -> dim
//   logits = n(h)·Wh + bh                              per-waypoint head, dim -> K
// with n = identity (norm=none, the default) or a layer norm with learned gain
// and bias (norm=pre: the pre-LN transformer, one norm before each sub-layer
// and one before the head). obs (M, N, F) -> logits (M, N, K) for any M, N;
// permuting an instance's waypoints permutes its logits the same way.
// Init from the seed, in this order: embed (Xavier), then per layer Q, K, V, O
// (Xavier), W1 (He, it feeds a ReLU), W2 (Xavier), then the head (Xavier);
// layer norms start at gain 1, bias 0. Every pass runs in the fixed tasks of
// row_tasks.hpp on the agent's workers (set_workers): the same bits on any pool.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "agents/agent.hpp"
#include "agents/linear.hpp"
#include "agents/registry.hpp"
#include "agents/layer_norm.hpp"
#include "agents/residual_attention.hpp"
#include "agents/residual_feed_forward.hpp"
#include "env/error.hpp"

namespace mrta {

namespace {

constexpr OptionSpec attention_options[] = {
    features_option,
    {"dim", "64", "model width d (embedding and attention), 1..1024, divisible by heads"},
    {"heads", "4", "attention heads per layer, 1..64; each has d/heads dimensions"},
    {"layers", "2", "encoder layers (self-attention + feed-forward, each with a residual), 1..16"},
    {"ff", "128", "hidden units of each layer's feed-forward, 1..4096"},
    {"norm", "pre", "layer norm: pre (before each sub-layer and the head; without it training at lr 0.002 collapsed to one robot), or none"},
};

// One encoder layer: h' = h + MHSA(n(h)), then h + ff(n(h')); `mid` keeps h' for the backward.
struct EncoderLayer {
  EncoderLayer(int dim, int heads, int ff, bool norm, Pcg64& rng)
      : attention(dim, heads, norm, rng), feed_forward(dim, ff, norm, rng) {}

  ResidualAttention attention;
  ResidualFeedForward feed_forward;
  RowMatrix mid;
};

class AttentionAgent final : public Agent {
 public:
  AttentionAgent(const AgentDims& dims, const AgentOptions& options, std::uint64_t seed)
      : Agent("attention", dims, options),
        embed_(dims.features, checked_dim(options)),
        head_(embed_.outputs(), dims.robots) {
    const int dim = embed_.outputs();
    const int heads = int_option("attention", options, "heads", 1, 64);
    const int layers = int_option("attention", options, "layers", 1, 16);
    const int ff = int_option("attention", options, "ff", 1, 4096);
    const std::string& norm = options.at("norm");
    if (norm != "none" && norm != "pre")
      throw Error("agent 'attention': option norm='" + norm + "': expected none or pre");
    Pcg64 rng(seed);
    embed_.init_xavier(rng);
    layers_.reserve(static_cast<std::size_t>(layers));
    for (int l = 0; l < layers; ++l) layers_.emplace_back(dim, heads, ff, norm == "pre", rng);
    head_.init_xavier(rng);
    if (norm == "pre") final_norm_ = std::make_unique<LayerNorm>(dim);
    stream_.resize(static_cast<std::size_t>(layers) + 1);

    add_parameters(embed_.parameters("embed"));
    for (std::size_t l = 0; l < layers_.size(); ++l) {
      EncoderLayer& layer = layers_[l];
      const std::string prefix = "layer" + std::to_string(l);
      add_parameters(layer.attention.parameters(prefix + ".norm0", prefix + ".attention"));
      add_parameters(layer.feed_forward.parameters(prefix + ".norm1", prefix + ".ff"));
    }
    if (final_norm_) add_parameters(final_norm_->parameters("norm"));
    add_parameters(head_.parameters("head"));
  }

 private:
  // dim is read first (the embedding's width); heads must divide it.
  static int checked_dim(const AgentOptions& options) {
    const int dim = int_option("attention", options, "dim", 1, 1024);
    const int heads = int_option("attention", options, "heads", 1, 64);
    if (dim % heads != 0)
      throw Error("agent 'attention': option dim='" + std::to_string(dim) + "' must be divisible by option heads='" +
                  std::to_string(heads) + "'");
    return dim;
  }

  void forward_impl(const Batch& obs, Batch& logits) override {
    WorkerPool* pool = workers();
    embed_.forward_tasks(obs.data, stream_[0], pool);
    for (std::size_t l = 0; l < layers_.size(); ++l) {
      EncoderLayer& layer = layers_[l];
      layer.attention.forward(stream_[l], obs.n, layer.mid, pool);
      layer.feed_forward.forward(layer.mid, stream_[l + 1], pool);
    }
    if (final_norm_) final_norm_->forward(stream_.back(), final_normed_, pool);
    head_.forward_tasks(final_norm_ ? final_normed_ : stream_.back(), logits.data, pool);
  }

  // grad_ is dL/dh for the stream after layer l as the loop goes down.
  void backward_impl(const Batch& obs, const Batch& dlogits) override {
    WorkerPool* pool = workers();
    head_.gradient_tasks(final_norm_ ? final_normed_ : stream_.back(), dlogits.data, pool);
    if (final_norm_) {
      head_.backward_tasks(dlogits.data, scratch_, pool);
      grad_.setZero(scratch_.rows(), scratch_.cols());
      final_norm_->backward(scratch_, grad_, pool);
    } else {
      head_.backward_tasks(dlogits.data, grad_, pool);
    }
    for (std::size_t l = layers_.size(); l-- > 0;) {
      layers_[l].feed_forward.backward(grad_, pool);
      layers_[l].attention.backward(grad_, pool);
    }
    embed_.gradient_tasks(obs.data, grad_, pool);
  }

  Linear embed_, head_;
  std::vector<EncoderLayer> layers_;
  std::unique_ptr<LayerNorm> final_norm_;  // before the head; null for norm=none
  std::vector<RowMatrix> stream_;          // stream_[l]: the residual stream entering layer l; back(): after the last
  RowMatrix final_normed_;                 // n(stream_.back())
  RowMatrix scratch_, grad_;
};

}  // namespace

extern const AgentSpec attention_agent{
    "attention", "transformer encoder over each instance's waypoints (self-attention + feed-forward, residuals)",
    attention_options, &construct_agent<AttentionAgent>};

}  // namespace mrta
