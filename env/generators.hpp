// Seeded instance generators. Uniform instances are NumPy-exact:
// uniform_instance(n, seed).waypoints == numpy.random.default_rng(seed).random((n, 2)).
#pragma once

#include <cstdint>

#include "env/instance.hpp"
#include "env/rng.hpp"

namespace mrta {

// n >= 0 points uniform on [0,1)², drawn row by row (x then y), continuing `rng`'s stream.
Points uniform_points(int n, Pcg64& rng);

// n >= 1 (else mrta::Error). Name: "uniform-n<N>-s<seed>".
Instance uniform_instance(int n, std::uint64_t seed);

// Gaussian blobs: `clusters` centres uniform on [0,1)², each point picks a
// centre uniformly and adds N(0, spread²) noise per axis (points may leave the
// unit square). One Pcg64(seed) stream: the centres as uniform_points(clusters),
// then per point its centre (Pcg64::below) and x, y noise (Pcg64::normal).
struct ClusteredDef {
  int clusters = 3;       // >= 1
  double spread = 0.05;   // standard deviation per axis, unit-square units, > 0
};

// n >= 1 and a valid `def` (else mrta::Error). Name: "clustered-n<N>-c<clusters>-s<seed>".
Instance clustered_instance(int n, std::uint64_t seed, const ClusteredDef& def = {});

}  // namespace mrta
