#include "benchmarks/suite/dan_test_set.hpp"

#include <string>

#include "env/error.hpp"
#include "env/mt19937.hpp"

namespace mrta::bench {

Instance dan_instance(int n, int index) {
  if (n < 2) throw Error("DAN test set: n counts the depot and at least one target, got n = " + std::to_string(n));
  if (index < 0 || index >= dan_test_size)
    throw Error("DAN test set: instance " + std::to_string(index) + " does not exist (0.." +
                std::to_string(dan_test_size - 1) + ")");
  Mt19937 rng(static_cast<std::uint32_t>(index));
  Instance instance;
  instance.name = "dan-n" + std::to_string(n) + "-i" + std::to_string(index);
  instance.waypoints.resize(n, 2);
  // The depot's draw and the targets' draw are one stream, row by row (x then
  // y), as NumPy fills C-ordered arrays: together they are rand(n, 2).
  for (int i = 0; i < n; ++i)
    for (int axis = 0; axis < 2; ++axis)
      instance.waypoints(i, axis) = static_cast<double>(static_cast<float>(rng.uniform()));
  return instance;
}

}  // namespace mrta::bench
