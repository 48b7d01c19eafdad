// Random numbers, bit-identical to NumPy's legacy generator: RandomState(seed)
// and np.random.seed(seed) with an integer seed are MT19937 seeded by
// init_genrand (Matsumoto and Nishimura's reference seeding), and
// random_sample() / rand() build each double from two 32-bit draws, the top
// 27 and 26 bits: (a·2^26 + b) / 2^53. DAN's test set (marmotlab/DAN) and much
// older learned-routing code draw their instances this way; env/rng.hpp's
// Pcg64 is the newer numpy.random.default_rng.
#pragma once

#include <cstdint>
#include <random>

namespace mrta {

class Mt19937 {
 public:
  using result_type = std::uint32_t;

  // == numpy.random.RandomState(seed); NumPy accepts exactly 0..2^32-1.
  explicit Mt19937(std::uint32_t seed = 5489) : engine_(seed) {}

  std::uint32_t operator()() { return static_cast<std::uint32_t>(engine_()); }  // next tempered 32-bit output
  double uniform();  // [0, 1), 53 bits from two draws: == RandomState.random_sample()

  static constexpr std::uint32_t min() { return 0; }
  static constexpr std::uint32_t max() { return ~std::uint32_t{0}; }

 private:
  // std::mt19937's seed(value) is init_genrand and its output is MT19937's
  // tempering: the same stream as NumPy's mt19937 core, so the engine is the
  // standard library's and this class adds NumPy's seeding range and doubles.
  std::mt19937 engine_;
};

}  // namespace mrta
