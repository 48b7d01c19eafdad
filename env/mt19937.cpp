#include "env/mt19937.hpp"

namespace mrta {

double Mt19937::uniform() {
  // numpy/random/src/mt19937: mt19937_next_double. The first draw gives the
  // high 27 bits, the second the low 26; the order matters for the stream.
  const std::uint32_t high = (*this)() >> 5;
  const std::uint32_t low = (*this)() >> 6;
  return (static_cast<double>(high) * 67108864.0 + static_cast<double>(low)) * (1.0 / 9007199254740992.0);
}

}  // namespace mrta
