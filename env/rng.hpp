// Random numbers, bit-identical to NumPy's default generator:
// numpy.random.default_rng(seed) is PCG64 (XSL-RR 128/64) seeded through
// SeedSequence(seed), and .random() takes the top 53 bits of each draw.
// The paper trains on uniform instances drawn exactly this way.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace mrta {

// PCG64's 128-bit state; __extension__ keeps -pedantic quiet about the GCC/Clang type.
__extension__ typedef unsigned __int128 uint128;

// NumPy's SeedSequence (pool size 4), for seeds given as 32-bit words (a
// non-negative integer seed is split into little-endian 32-bit words).
class SeedSequence {
 public:
  explicit SeedSequence(std::uint64_t seed);
  explicit SeedSequence(std::span<const std::uint32_t> entropy);

  std::vector<std::uint32_t> generate_state32(std::size_t words) const;
  std::vector<std::uint64_t> generate_state64(std::size_t words) const;

 private:
  std::array<std::uint32_t, 4> pool_{};
};

class Pcg64 {
 public:
  using result_type = std::uint64_t;

  explicit Pcg64(std::uint64_t seed = 0);          // == numpy.random.default_rng(seed)
  explicit Pcg64(const SeedSequence& sequence);

  std::uint64_t operator()();                      // next raw 64-bit output
  double uniform();                                // [0, 1), == Generator.random()
  std::uint64_t below(std::uint64_t bound);        // uniform integer in [0, bound), bound >= 1
  double normal();                                 // standard normal (Marsaglia polar; not NumPy's ziggurat)

  static constexpr std::uint64_t min() { return 0; }
  static constexpr std::uint64_t max() { return ~std::uint64_t{0}; }

  // Full state, for checkpoints: {state_hi, state_lo, inc_hi, inc_lo}.
  std::array<std::uint64_t, 4> state() const;
  void set_state(const std::array<std::uint64_t, 4>& words);

 private:
  uint128 state_ = 0;
  uint128 inc_ = 0;
};

// A child seed for stream `index` of a run seeded with `seed`: independent
// streams per instance or per robot, whatever thread handles them.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index);

}  // namespace mrta
