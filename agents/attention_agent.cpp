// `attention`: a transformer encoder over the waypoints of each instance, so a
// waypoint's allocation can depend on where the others are. Per instance (the
// N waypoints of one instance attend to each other; instances never mix):
//   h_0 = x·We + be                                    embed, F -> dim
//   for each of `layers` encoder layers:
//     h' = h + MHSA(n(h))                              heads, scaled dot-product (agents/self_attention.hpp)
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
#include "agents/relu.hpp"
#include "agents/self_attention.hpp"
#include "env/error.hpp"

namespace mrta {

namespace {

constexpr OptionSpec attention_options[] = {
    {"dim", "64", "model width d (embedding and attention), 1..1024, divisible by heads"},
    {"heads", "4", "attention heads per layer, 1..64; each has d/heads dimensions"},
    {"layers", "2", "encoder layers (self-attention + feed-forward, each with a residual), 1..16"},
    {"ff", "128", "hidden units of each layer's feed-forward, 1..4096"},
    {"norm", "pre", "layer norm: pre (before each sub-layer and the head; without it training at lr 0.002 collapsed to one robot), or none"},
};

// Layer norm over each row's d entries: y = (x − mean) / √(var + ε) ⊙ gain + bias.
// Rows are independent, so both passes run in row chunks; the gain and bias
// gradients sum over all rows per column block (row_tasks.hpp).
class LayerNorm {
 public:
  explicit LayerNorm(int dim)
      : gain(RowMatrix::Ones(1, dim)), bias(RowMatrix::Zero(1, dim)),
        gain_grad(RowMatrix::Zero(1, dim)), bias_grad(RowMatrix::Zero(1, dim)) {}

  void forward(const RowMatrix& x, RowMatrix& y, WorkerPool* pool) {
    mean_.resize(x.rows());
    inv_std_.resize(x.rows());
    normed_.resize(x.rows(), x.cols());
    y.resize(x.rows(), x.cols());
    run_tasks(pool, range_count(x.rows(), row_chunk), [&](int chunk) {
      const IndexRange r = range_at(chunk, x.rows(), row_chunk);
      auto mean = mean_.segment(r.begin, r.count), inv_std = inv_std_.segment(r.begin, r.count);
      auto normed = normed_.middleRows(r.begin, r.count);
      mean = x.middleRows(r.begin, r.count).array().rowwise().mean();
      normed = x.middleRows(r.begin, r.count).array().colwise() - mean;
      inv_std = (normed.array().square().rowwise().mean() + epsilon).rsqrt();
      normed.array().colwise() *= inv_std;
      y.middleRows(r.begin, r.count) = (normed.array().rowwise() * gain.row(0).array()).rowwise() + bias.row(0).array();
    });
  }

  // Accumulates the gain and bias gradients for dy at the last forward and ADDS dL/dx to dx.
  // dx = (g − mean(g) − x̂·mean(g ⊙ x̂)) / √(var + ε), g = dy ⊙ gain.
  void backward(const RowMatrix& dy, RowMatrix& dx, WorkerPool* pool) {
    run_tasks(pool, range_count(dy.cols(), column_block), [&](int block) {
      const IndexRange c = range_at(block, dy.cols(), column_block);
      const auto d = dy.middleCols(c.begin, c.count);
      gain_grad.middleCols(c.begin, c.count) += (d.array() * normed_.middleCols(c.begin, c.count).array()).colwise().sum().matrix();
      bias_grad.middleCols(c.begin, c.count) += d.colwise().sum();
    });
    g_.resize(dy.rows(), dy.cols());
    g_mean_.resize(dy.rows());
    gx_mean_.resize(dy.rows());
    run_tasks(pool, range_count(dy.rows(), row_chunk), [&](int chunk) {
      const IndexRange r = range_at(chunk, dy.rows(), row_chunk);
      const auto normed = normed_.middleRows(r.begin, r.count);
      auto g = g_.middleRows(r.begin, r.count);
      g = dy.middleRows(r.begin, r.count).array().rowwise() * gain.row(0).array();
      auto g_mean = g_mean_.segment(r.begin, r.count), gx_mean = gx_mean_.segment(r.begin, r.count);
      g_mean = g.array().rowwise().mean();
      gx_mean = (g.array() * normed.array()).rowwise().mean();
      g.array().colwise() -= g_mean;
      g.array() -= normed.array().colwise() * gx_mean;
      g.array().colwise() *= inv_std_.segment(r.begin, r.count);
      dx.middleRows(r.begin, r.count) += g;
    });
  }

  std::vector<ParamRef> parameters(const std::string& prefix) {
    return {{prefix + ".gain", &gain, &gain_grad}, {prefix + ".bias", &bias, &bias_grad}};
  }

  static constexpr double epsilon = 1e-5;
  RowMatrix gain, bias, gain_grad, bias_grad;  // 1×d each

 private:
  RowMatrix normed_, g_;            // x̂ of the last forward; backward scratch
  Eigen::ArrayXd mean_, inv_std_, g_mean_, gx_mean_;  // per row
};

struct EncoderLayer {
  EncoderLayer(int dim, int heads, int ff, bool norm, Pcg64& rng)
      : attention(dim, heads, rng), ff0(dim, ff), ff1(ff, dim) {
    ff0.init_he(rng);
    ff1.init_xavier(rng);
    if (norm) {
      norm0 = std::make_unique<LayerNorm>(dim);
      norm1 = std::make_unique<LayerNorm>(dim);
    }
  }

  SelfAttention attention;
  Linear ff0, ff1;                           // dim -> ff (ReLU) -> dim
  std::unique_ptr<LayerNorm> norm0, norm1;   // before the attention and the feed-forward; null for norm=none
  RowMatrix normed0, mid, normed1, hidden;   // n(h), h', n(h'), relu(W1·n(h') + b1)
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
      if (layer.norm0) add_parameters(layer.norm0->parameters(prefix + ".norm0"));
      add_parameters(layer.attention.parameters(prefix + ".attention"));
      if (layer.norm1) add_parameters(layer.norm1->parameters(prefix + ".norm1"));
      add_parameters(layer.ff0.parameters(prefix + ".ff0"));
      add_parameters(layer.ff1.parameters(prefix + ".ff1"));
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
      const RowMatrix& h = stream_[l];
      if (layer.norm0) layer.norm0->forward(h, layer.normed0, pool);
      layer.attention.forward(layer.norm0 ? layer.normed0 : h, obs.n, scratch_, pool);
      layer.mid = h + scratch_;
      if (layer.norm1) layer.norm1->forward(layer.mid, layer.normed1, pool);
      layer.ff0.forward_tasks(layer.norm1 ? layer.normed1 : layer.mid, layer.hidden, pool);
      Relu::forward(layer.hidden, layer.hidden);
      layer.ff1.forward_tasks(layer.hidden, scratch_, pool);
      stream_[l + 1] = layer.mid + scratch_;
    }
    if (final_norm_) final_norm_->forward(stream_.back(), final_normed_, pool);
    head_.forward_tasks(final_norm_ ? final_normed_ : stream_.back(), logits.data, pool);
  }

  // grad_ is dL/dh for the stream after layer l as the loop goes down; scratch_ the gradient at a sub-layer's input.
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
      EncoderLayer& layer = layers_[l];
      // h = h' + ff(n(h')): the residual passes grad_ through, the feed-forward adds its part.
      layer.ff1.gradient_tasks(layer.hidden, grad_, pool);
      layer.ff1.backward_tasks(grad_, hidden_grad_, pool);
      Relu::backward(layer.hidden, hidden_grad_, hidden_grad_);
      layer.ff0.gradient_tasks(layer.norm1 ? layer.normed1 : layer.mid, hidden_grad_, pool);
      if (layer.norm1) {
        layer.ff0.backward_tasks(hidden_grad_, scratch_, pool);
        layer.norm1->backward(scratch_, grad_, pool);
      } else {
        layer.ff0.backward_add_tasks(hidden_grad_, grad_, pool);
      }
      // h' = h + attention(n(h)): likewise.
      if (layer.norm0) {
        scratch_.setZero(grad_.rows(), grad_.cols());
        layer.attention.backward(layer.normed0, grad_, scratch_, pool);
        layer.norm0->backward(scratch_, grad_, pool);
      } else {
        layer.attention.backward(stream_[l], grad_, grad_, pool);
      }
    }
    embed_.gradient_tasks(obs.data, grad_, pool);
  }

  Linear embed_, head_;
  std::vector<EncoderLayer> layers_;
  std::unique_ptr<LayerNorm> final_norm_;  // before the head; null for norm=none
  std::vector<RowMatrix> stream_;          // stream_[l]: the residual stream entering layer l; back(): after the last
  RowMatrix final_normed_;                 // n(stream_.back())
  RowMatrix scratch_, grad_, hidden_grad_;
};

}  // namespace

extern const AgentSpec attention_agent{
    "attention", "transformer encoder over each instance's waypoints (self-attention + feed-forward, residuals)",
    attention_options, &construct_agent<AttentionAgent>};

}  // namespace mrta
