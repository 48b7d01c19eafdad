#include "env/rng.hpp"

#include <cmath>

namespace mrta {

namespace {
// Constants of numpy/random/bit_generator.pyx.
constexpr std::uint32_t init_a = 0x43b0d7e5, mult_a = 0x931e8875;
constexpr std::uint32_t init_b = 0x8b51f9dd, mult_b = 0x58f38ded;
constexpr std::uint32_t mix_mult_l = 0xca01f9dd, mix_mult_r = 0x4973f715;
constexpr int xshift = 16;

std::uint32_t hashmix(std::uint32_t value, std::uint32_t& hash_const) {
  value ^= hash_const;
  hash_const *= mult_a;
  value *= hash_const;
  value ^= value >> xshift;
  return value;
}

std::uint32_t mix(std::uint32_t x, std::uint32_t y) {
  std::uint32_t result = mix_mult_l * x - mix_mult_r * y;
  result ^= result >> xshift;
  return result;
}

std::vector<std::uint32_t> words_of(std::uint64_t seed) {
  std::vector<std::uint32_t> words{static_cast<std::uint32_t>(seed)};
  if (seed >> 32) words.push_back(static_cast<std::uint32_t>(seed >> 32));
  return words;
}

constexpr uint128 pcg_multiplier =
    (static_cast<uint128>(2549297995355413924ULL) << 64) | 4865540595714422341ULL;
}  // namespace

SeedSequence::SeedSequence(std::uint64_t seed) : SeedSequence(std::span<const std::uint32_t>(words_of(seed))) {}

SeedSequence::SeedSequence(std::span<const std::uint32_t> entropy) {
  std::uint32_t hash_const = init_a;
  for (std::size_t i = 0; i < pool_.size(); ++i)
    pool_[i] = hashmix(i < entropy.size() ? entropy[i] : 0u, hash_const);
  for (std::size_t src = 0; src < pool_.size(); ++src)
    for (std::size_t dst = 0; dst < pool_.size(); ++dst)
      if (src != dst) pool_[dst] = mix(pool_[dst], hashmix(pool_[src], hash_const));
  for (std::size_t src = pool_.size(); src < entropy.size(); ++src)
    for (std::size_t dst = 0; dst < pool_.size(); ++dst)
      pool_[dst] = mix(pool_[dst], hashmix(entropy[src], hash_const));
}

std::vector<std::uint32_t> SeedSequence::generate_state32(std::size_t words) const {
  std::vector<std::uint32_t> state(words);
  std::uint32_t hash_const = init_b;
  for (std::size_t i = 0; i < words; ++i) {
    std::uint32_t value = pool_[i % pool_.size()];
    value ^= hash_const;
    hash_const *= mult_b;
    value *= hash_const;
    value ^= value >> xshift;
    state[i] = value;
  }
  return state;
}

std::vector<std::uint64_t> SeedSequence::generate_state64(std::size_t words) const {
  // NumPy views pairs of 32-bit words as little-endian 64-bit words.
  const auto half = generate_state32(2 * words);
  std::vector<std::uint64_t> state(words);
  for (std::size_t i = 0; i < words; ++i)
    state[i] = static_cast<std::uint64_t>(half[2 * i]) | (static_cast<std::uint64_t>(half[2 * i + 1]) << 32);
  return state;
}

Pcg64::Pcg64(std::uint64_t seed) : Pcg64(SeedSequence(seed)) {}

Pcg64::Pcg64(const SeedSequence& sequence) {
  const auto words = sequence.generate_state64(4);
  const uint128 initstate = (static_cast<uint128>(words[0]) << 64) | words[1];
  const uint128 initseq = (static_cast<uint128>(words[2]) << 64) | words[3];
  // pcg_setseq_128_srandom_r
  state_ = 0;
  inc_ = (initseq << 1) | 1;
  state_ = state_ * pcg_multiplier + inc_;
  state_ += initstate;
  state_ = state_ * pcg_multiplier + inc_;
}

std::uint64_t Pcg64::operator()() {
  state_ = state_ * pcg_multiplier + inc_;
  const auto hi = static_cast<std::uint64_t>(state_ >> 64);
  const auto lo = static_cast<std::uint64_t>(state_);
  const unsigned rot = static_cast<unsigned>(state_ >> 122);
  const std::uint64_t x = hi ^ lo;
  return (x >> rot) | (x << ((64 - rot) & 63));
}

double Pcg64::uniform() { return static_cast<double>((*this)() >> 11) * (1.0 / 9007199254740992.0); }

std::uint64_t Pcg64::below(std::uint64_t bound) {
  // Lemire's nearly-divisionless method: unbiased, one draw in the common case.
  uint128 product = static_cast<uint128>((*this)()) * bound;
  auto low = static_cast<std::uint64_t>(product);
  if (low < bound) {
    const std::uint64_t threshold = (0 - bound) % bound;
    while (low < threshold) {
      product = static_cast<uint128>((*this)()) * bound;
      low = static_cast<std::uint64_t>(product);
    }
  }
  return static_cast<std::uint64_t>(product >> 64);
}

double Pcg64::normal() {
  double u, v, s;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  // The pair's second normal is dropped so the state alone describes the stream.
  return u * std::sqrt(-2.0 * std::log(s) / s);
}

std::array<std::uint64_t, 4> Pcg64::state() const {
  return {static_cast<std::uint64_t>(state_ >> 64), static_cast<std::uint64_t>(state_),
          static_cast<std::uint64_t>(inc_ >> 64), static_cast<std::uint64_t>(inc_)};
}

void Pcg64::set_state(const std::array<std::uint64_t, 4>& words) {
  state_ = (static_cast<uint128>(words[0]) << 64) | words[1];
  inc_ = (static_cast<uint128>(words[2]) << 64) | words[3];
}

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index) {
  // SeedSequence over (seed words, index words): NumPy's own way to spawn streams.
  const std::uint32_t entropy[4] = {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                                    static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(index >> 32)};
  const auto words = SeedSequence(std::span<const std::uint32_t>(entropy)).generate_state64(1);
  return words[0];
}

}  // namespace mrta
