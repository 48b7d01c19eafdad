// `fleet`: one model for any number of robots. Waypoint tokens and robot
// tokens attend to each other, and a waypoint's logit for robot k is the dot
// product of their embeddings, so K is whatever the call's robot tokens say.
// Per instance (N waypoints, K robots; instances never mix):
//   H = encoder(x·We + be)                    `layers` pre-LN encoder layers over the waypoints
//   Ĥ = n(H)
//   t_k = [robot features_k, code(k, K)]      the env's tokens (env/features.hpp), then
//                                             cos, sin(2π·j·k/K) for j = 1..harmonics, and 1/K,
//                                             then with seeds robot k's seed
//                                             (agents/robot_seeds.hpp: centroid, offset, share)
//   R = t·Wr + br
//   `robot_layers` times:                     robots look at the waypoints, then at each other
//     R = R + MHA(n(R) -> Ĥ);  R = R + MHSA(n(R));  R = R + ff(n(R))
//   R̂ = n(R)
//   κ_k = R̂_k·Wk + bk, with centre: minus the instance's mean over its K robots
//   u(n, k) = ⟨Ĥ_n·Wq, κ_k⟩ / √d
//             − β_m·prior(n, k) with seeds: prior 1 where the seeds' clustering did not
//               give n to k (else 0), β_m = softplus([mean_n Ĥ_n, fit_m, log K]·wg + bg) a
//               per-instance gate, fit_m how tightly the seeds fit (robot_seeds.hpp)
//               (wg = 0, β = 0.5 at init, Wk scaled by 1/10 so u starts near 0): a fresh
//               agent allocates as its seeds do, and training learns where to depart
//   logits = clip·tanh(u) for clip > 0 (Kool et al.'s bounded logits), else u
// Why centre the keys: softmax over k ignores a shift common to a waypoint's
// K logits, so the policy gradient never holds that shift back, and Adam's
// steps of fixed size let it drift; once it is a few units, clip·tanh
// saturates all K logits alike: the policy is uniform and its gradient 0 for
// good (an uncentred run from scratch on N up to 200, seed 1, did that within
// 100 steps: its Xavier keys started the shift at 6 of the clip's 10 (rms), option
// key_init=small at 0.3). With the keys centred, Σ_k u(n, k) = 0 and no such shift exists;
// centred retrains of the shipped curriculum came out 1.1 and 0.5 % weaker
// in two seeds (docs/agents.md), so the uncentred keys stay an option, and
// the trainer warns when a run freezes (learners/frozen_run.hpp); with
// key_init=small the uncentred curriculum trained as well as with Xavier keys
// in two seeds, and the run that froze learned.
// Robots with their own docks are told apart by their tokens; where they are
// interchangeable (free or shared depots) only the code tells them apart. The
// code spreads K robots evenly round a circle, whatever K is: a learned table
// would fix the largest K, and an index code would make robot 0 of K = 2 the
// same as robot 0 of K = 10 although the two have different shares to take.
// obs (M, N, F) + robot tokens (M, K, G) -> logits (M, N, K) for any M, N, K.
// Init from the seed, in order: the waypoint embedding (Xavier), each encoder
// layer (Q, K, V, O Xavier; ff He then Xavier), the robot embedding (Xavier),
// each robot layer (cross Q, K, V, O; self Q, K, V, O; ff), then Wq, Wk (Xavier);
// the gate last (with seeds only, so checkpoints without seeds keep their layout).
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent.hpp"
#include "agents/layer_norm.hpp"
#include "agents/linear.hpp"
#include "agents/registry.hpp"
#include "agents/residual_attention.hpp"
#include "agents/residual_feed_forward.hpp"
#include "agents/robot_seeds.hpp"
#include "env/error.hpp"

namespace mrta {

namespace {

constexpr OptionSpec fleet_options[] = {
    {"features", "relative", "waypoint features: relative (offset, distance, direction from the depot or dock) or xy"},
    {"dim", "64", "model width d, 1..1024, divisible by heads"},
    {"heads", "4", "attention heads, 1..64"},
    {"layers", "2", "encoder layers over the waypoints, 1..16"},
    {"robot_layers", "2", "robot layers (robots attend to the waypoints, then to each other), 1..16"},
    {"ff", "128", "hidden units of each feed-forward, 1..4096"},
    {"harmonics", "2", "harmonics of the robots' circle code, 1..16"},
    {"clip", "10", "logits = clip·tanh(u) (0: raw u), 0..100"},
    {"centre", "1",
     "1: the robots' keys minus their mean, so a waypoint's K logits sum to 0 before the clip and cannot saturate "
     "together; 0: raw keys (checkpoints and runs from before the option)",
     "0"},
    {"key_init", "xavier",
     "xavier, or small: the keys' Xavier weights times 0.1 (as with seeds), so a fresh agent's u starts near 0 "
     "instead of at the clip's shoulder, where uncentred keys saturate together"},
    {"seeds", "none",
     "none (robots apart by their circle code), kmeans or single-link (robot tokens get the parts of that "
     "clustering, logits a gated prior towards it): for free or shared depots"},
};

struct EncoderLayer {
  EncoderLayer(int dim, int heads, int ff, Pcg64& rng) : attention(dim, heads, true, rng), feed_forward(dim, ff, true, rng) {}
  ResidualAttention attention;
  ResidualFeedForward feed_forward;
  RowMatrix mid;  // after the attention
};

struct RobotLayer {
  RobotLayer(int dim, int heads, int ff, Pcg64& rng)
      : cross(dim, heads, true, rng), self(dim, heads, true, rng), feed_forward(dim, ff, true, rng) {}
  ResidualAttention cross, self;
  ResidualFeedForward feed_forward;
  RowMatrix after_cross, after_self;
};

int checked_dim(const AgentOptions& options) {
  const int dim = int_option("fleet", options, "dim", 1, 1024);
  const int heads = int_option("fleet", options, "heads", 1, 64);
  if (dim % heads != 0)
    throw Error("agent 'fleet': option dim='" + std::to_string(dim) + "' must be divisible by option heads='" +
                std::to_string(heads) + "'");
  return dim;
}

// β at init: with u near 0 a waypoint's logit is 0 for its seed's robot and
// −clip·tanh(0.5) ≈ −4.6 for each other, so a fresh agent's greedy allocation
// is its seeds' and a sample moves about one waypoint in a hundred per other
// robot: exploration enough for the instance baseline to see differences
// (at β = 1, −7.6, the samples of an instance were nearly all the same plan
// and the gradient vanished).
constexpr double kInitialPriorWeight = 0.5;
constexpr double kSmallKeyScale = 0.1;

double softplus(double z) { return z > 30 ? z : std::log1p(std::exp(z)); }
double sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }

const std::string& key_init(const AgentOptions& options) {
  const std::string& init = options.at("key_init");
  if (init != "xavier" && init != "small")
    throw Error("agent 'fleet': option key_init='" + init + "': expected xavier or small");
  return init;
}

std::optional<SeedMethod> seed_method(const AgentOptions& options) {
  const std::string& seeds = options.at("seeds");
  if (seeds == "none") return std::nullopt;
  if (seeds == "kmeans") return SeedMethod::kmeans;
  if (seeds == "single-link") return SeedMethod::single_link;
  throw Error("agent 'fleet': option seeds='" + seeds + "': expected none, kmeans or single-link");
}

class FleetAgent final : public Agent {
 public:
  FleetAgent(const AgentDims& dims, const AgentOptions& options, std::uint64_t seed)
      : Agent("fleet", dims, options),
        harmonics_(int_option("fleet", options, "harmonics", 1, 16)),
        clip_(int_option("fleet", options, "clip", 0, 100)),
        centre_(int_option("fleet", options, "centre", 0, 1) == 1),
        seeds_(seed_method(options)),
        seeded_(seeds_.has_value()),
        embed_(dims.features, checked_dim(options)),
        robot_embed_(dims.robot_features + 2 * harmonics_ + 1 + (seeded_ ? robot_seed_count : 0), embed_.outputs()),
        waypoint_norm_(embed_.outputs()),
        robot_norm_(embed_.outputs()),
        query_(embed_.outputs(), embed_.outputs()),
        key_(embed_.outputs(), embed_.outputs()),
        gate_(seeded_ ? embed_.outputs() + 2 : 0, seeded_ ? 1 : 0) {  // sized only when used: checkpoints count every weight
    const int dim = embed_.outputs();
    const int heads = int_option("fleet", options, "heads", 1, 64);
    const int layers = int_option("fleet", options, "layers", 1, 16);
    const int robot_layers = int_option("fleet", options, "robot_layers", 1, 16);
    const int ff = int_option("fleet", options, "ff", 1, 4096);
    Pcg64 rng(seed);
    embed_.init_xavier(rng);
    encoder_.reserve(static_cast<std::size_t>(layers));
    for (int l = 0; l < layers; ++l) encoder_.emplace_back(dim, heads, ff, rng);
    robot_embed_.init_xavier(rng);
    robots_.reserve(static_cast<std::size_t>(robot_layers));
    for (int l = 0; l < robot_layers; ++l) robots_.emplace_back(dim, heads, ff, rng);
    query_.init_xavier(rng);
    key_.init_xavier(rng);
    // With seeds, the seeds' prior, not chance, decides a fresh agent's allocation. Without, Xavier keys give
    // scores u of order 1 that a waypoint's K robots mostly share (their tokens differ only in the code), so
    // uncentred logits start several units off 0 together, near the clip's flat part; small keys start them at 0.
    const bool small_keys = key_init(options) == "small";  // checked with seeds too, where it changes nothing
    if (seeded_ || small_keys) key_.weight *= kSmallKeyScale;
    stream_.resize(encoder_.size() + 1);
    robot_stream_.resize(robots_.size() + 1);

    add_parameters(embed_.parameters("embed"));
    for (std::size_t l = 0; l < encoder_.size(); ++l) {
      const std::string prefix = "layer" + std::to_string(l);
      add_parameters(encoder_[l].attention.parameters(prefix + ".norm0", prefix + ".attention"));
      add_parameters(encoder_[l].feed_forward.parameters(prefix + ".norm1", prefix + ".ff"));
    }
    add_parameters(waypoint_norm_.parameters("waypoint_norm"));
    add_parameters(robot_embed_.parameters("robot_embed"));
    for (std::size_t l = 0; l < robots_.size(); ++l) {
      const std::string prefix = "robot" + std::to_string(l);
      add_parameters(robots_[l].cross.parameters(prefix + ".norm0", prefix + ".cross"));
      add_parameters(robots_[l].self.parameters(prefix + ".norm1", prefix + ".self"));
      add_parameters(robots_[l].feed_forward.parameters(prefix + ".norm2", prefix + ".ff"));
    }
    add_parameters(robot_norm_.parameters("robot_norm"));
    add_parameters(query_.parameters("query"));
    add_parameters(key_.parameters("key"));
    if (seeded_) {
      gate_.bias(0, 0) = std::log(std::expm1(kInitialPriorWeight));  // softplus⁻¹; weights stay 0
      add_parameters(gate_.parameters("seed_gate"));
    }
  }

 private:
  // t_k: the env's features of robot k, then its place on the circle, then 1/K, then its seed.
  void build_tokens(const Batch& robots) {
    const int g = robots.c, k_count = robots.n;
    tokens_.resize(robots.data.rows(), robot_embed_.inputs());
    tokens_.leftCols(g) = robots.data;
    for (Eigen::Index row = 0; row < tokens_.rows(); ++row) {
      const double turn = 2.0 * std::numbers::pi * static_cast<double>(row % k_count) / k_count;
      for (int j = 1; j <= harmonics_; ++j) {
        tokens_(row, g + 2 * (j - 1)) = std::cos(j * turn);
        tokens_(row, g + 2 * (j - 1) + 1) = std::sin(j * turn);
      }
      tokens_(row, g + 2 * harmonics_) = 1.0 / k_count;
    }
    if (seeded_) tokens_.rightCols(robot_seed_count) = seed_tokens_;
  }

  // z_m of each instance from its mean waypoint embedding and how its seeds fit.
  void gate_prior(int instances, int n, int k_count, WorkerPool* pool) {
    const Eigen::Index d = waypoints_.cols();
    pooled_.resize(instances, d + 2);
    for (int m = 0; m < instances; ++m) {
      pooled_.row(m).head(d) = waypoints_.middleRows(m * n, n).colwise().mean();
      pooled_(m, d) = seed_fit_[static_cast<std::size_t>(m)].log_spread_ratio;
      pooled_(m, d + 1) = std::log(static_cast<double>(k_count));
    }
    gate_.forward_tasks(pooled_, gate_z_, pool);
  }

  // Each instance's seeds (tokens), prior and fit, from its (x, y) columns.
  void build_seeds(const Batch& obs, int k_count, WorkerPool* pool) {
    const int n = obs.n;
    seed_tokens_.resize(static_cast<Eigen::Index>(obs.m) * k_count, robot_seed_count);
    prior_.resize(obs.data.rows(), k_count);
    seed_fit_.resize(static_cast<std::size_t>(obs.m));
    run_tasks(pool, obs.m, [&](int m) {
      seed_fit_[static_cast<std::size_t>(m)] = robot_seeds(
          *seeds_, obs.data.middleRows(m * n, n), seed_tokens_.middleRows(m * k_count, k_count), prior_.middleRows(m * n, n));
    });
  }

  void forward_impl(const Batch& obs, Batch& logits) override {
    WorkerPool* pool = workers();
    const Batch& robots = robot_tokens();
    const int n = obs.n, k_count = robots.n;
    embed_.forward_tasks(obs.data, stream_[0], pool);
    for (std::size_t l = 0; l < encoder_.size(); ++l) {
      encoder_[l].attention.forward(stream_[l], n, encoder_[l].mid, pool);
      encoder_[l].feed_forward.forward(encoder_[l].mid, stream_[l + 1], pool);
    }
    waypoint_norm_.forward(stream_.back(), waypoints_, pool);

    if (seeded_) build_seeds(obs, k_count, pool);
    if (seeded_) gate_prior(obs.m, n, k_count, pool);
    build_tokens(robots);
    robot_embed_.forward_tasks(tokens_, robot_stream_[0], pool);
    for (std::size_t l = 0; l < robots_.size(); ++l) {
      RobotLayer& layer = robots_[l];
      layer.cross.forward(robot_stream_[l], k_count, waypoints_, n, layer.after_cross, pool);
      layer.self.forward(layer.after_cross, k_count, layer.after_self, pool);
      layer.feed_forward.forward(layer.after_self, robot_stream_[l + 1], pool);
    }
    robot_norm_.forward(robot_stream_.back(), robot_out_, pool);

    query_.forward_tasks(waypoints_, q_, pool);
    key_.forward_tasks(robot_out_, k_, pool);
    const double scale = 1.0 / std::sqrt(static_cast<double>(embed_.outputs()));
    run_tasks(pool, obs.m, [&](int m) {
      if (centre_) {
        auto keys = k_.middleRows(m * k_count, k_count);
        keys.rowwise() -= keys.colwise().mean();
      }
      auto u = logits.instance(m);
      u.noalias() = scale * q_.middleRows(m * n, n) * k_.middleRows(m * k_count, k_count).transpose();
      if (seeded_) u -= softplus(gate_z_(m, 0)) * prior_.middleRows(m * n, n);
      if (clip_ > 0) u.array() = clip_ * u.array().tanh();
    });
  }

  void backward_impl(const Batch& obs, const Batch& dlogits) override {
    WorkerPool* pool = workers();
    const Batch& logits = last_logits();
    const int n = obs.n, k_count = robot_tokens().n;
    const double scale = 1.0 / std::sqrt(static_cast<double>(embed_.outputs()));
    du_.resize(dlogits.data.rows(), dlogits.data.cols());
    dq_.resize(q_.rows(), q_.cols());
    dk_.resize(k_.rows(), k_.cols());
    gate_dz_.setZero(obs.m, 1);
    run_tasks(pool, obs.m, [&](int m) {
      auto du = du_.middleRows(m * n, n);
      // d(clip·tanh u)/du = clip·(1 − tanh²u) = clip − logit²/clip.
      if (clip_ > 0)
        du.array() = dlogits.instance(m).array() * (clip_ - logits.instance(m).array().square() / clip_);
      else
        du = dlogits.instance(m);
      // dL/dz_m = dL/dβ_m · softplus'(z_m), dL/dβ_m = −Σ du ⊙ prior.
      if (seeded_)
        gate_dz_(m, 0) = -(du.array() * prior_.middleRows(m * n, n).array()).sum() * sigmoid(gate_z_(m, 0));
      dq_.middleRows(m * n, n).noalias() = scale * du * k_.middleRows(m * k_count, k_count);
      auto dk = dk_.middleRows(m * k_count, k_count);
      dk.noalias() = scale * du.transpose() * q_.middleRows(m * n, n);
      // Centring is a projection (I − 11ᵀ/K), its own transpose: the raw keys' gradient is the centred one's, centred.
      if (centre_) dk.rowwise() -= dk.colwise().mean();
    });
    query_.gradient_tasks(waypoints_, dq_, pool);
    key_.gradient_tasks(robot_out_, dk_, pool);
    query_.backward_tasks(dq_, waypoint_grad_, pool);  // dL/dĤ, to which the gate and the robot layers add theirs
    if (seeded_) {
      gate_.gradient_tasks(pooled_, gate_dz_, pool);
      gate_.backward_tasks(gate_dz_, pooled_grad_, pool);
      const Eigen::Index d = waypoints_.cols();
      for (int m = 0; m < obs.m; ++m)  // the mean spreads dL/dpooled evenly over the instance's waypoints
        waypoint_grad_.middleRows(m * n, n).rowwise() += pooled_grad_.row(m).head(d) / static_cast<double>(n);
    }
    key_.backward_tasks(dk_, scratch_, pool);

    robot_grad_.setZero(scratch_.rows(), scratch_.cols());
    robot_norm_.backward(scratch_, robot_grad_, pool);
    for (std::size_t l = robots_.size(); l-- > 0;) {
      robots_[l].feed_forward.backward(robot_grad_, pool);
      robots_[l].self.backward(robot_grad_, pool);
      robots_[l].cross.backward(robot_grad_, waypoint_grad_, pool);
    }
    robot_embed_.gradient_tasks(tokens_, robot_grad_, pool);

    grad_.setZero(waypoint_grad_.rows(), waypoint_grad_.cols());
    waypoint_norm_.backward(waypoint_grad_, grad_, pool);
    for (std::size_t l = encoder_.size(); l-- > 0;) {
      encoder_[l].feed_forward.backward(grad_, pool);
      encoder_[l].attention.backward(grad_, pool);
    }
    embed_.gradient_tasks(obs.data, grad_, pool);
  }

  int harmonics_;
  double clip_;
  bool centre_;  // κ = keys minus their mean over the instance's robots
  std::optional<SeedMethod> seeds_;
  bool seeded_;
  Linear embed_, robot_embed_;
  std::vector<EncoderLayer> encoder_;
  std::vector<RobotLayer> robots_;
  LayerNorm waypoint_norm_, robot_norm_;
  Linear query_, key_;
  Linear gate_;  // with seeds: z_m = [mean_n Ĥ_n, fit_m, log K]·wg + bg, β_m = softplus(z_m)
  std::vector<RowMatrix> stream_, robot_stream_;  // residual streams entering each layer; back(): after the last
  RowMatrix waypoints_, tokens_, robot_out_;       // Ĥ, t, R̂
  RowMatrix q_, k_, du_, dq_, dk_;  // k_: κ, centred when centre_
  RowMatrix waypoint_grad_, robot_grad_, grad_, scratch_;
  RowMatrix seed_tokens_, prior_;                 // (M·K)×5 seeds, (M·N)×K prior
  RowMatrix pooled_, gate_z_, gate_dz_, pooled_grad_;  // M×(d+2), M×1, M×1, M×(d+2)
  std::vector<SeedFit> seed_fit_;                      // per instance
};

}  // namespace

extern const AgentSpec fleet_agent{
    "fleet",
    "waypoint and robot tokens attend to each other; logit(n, k) = <waypoint n, robot k> (robots on a circle code)",
    fleet_options, &construct_agent<FleetAgent>, /*any_robots=*/true, /*robot_tokens=*/true};

}  // namespace mrta
