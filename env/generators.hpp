// Seeded instance generators. Uniform instances are NumPy-exact:
// uniform_instance(n, seed).waypoints == numpy.random.default_rng(seed).random((n, 2)).
#pragma once

#include <cstdint>
#include <string_view>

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

// The same blobs continuing `rng`'s stream (the instance's draws, without its seeding).
Points clustered_points(int n, Pcg64& rng, const ClusteredDef& def);

// Where training and validation instances come from (`mrta train --distribution`).
enum class Distribution {
  uniform,    // uniform_points
  clustered,  // clustered_points with 2..8 blobs (one Pcg64::below(7) draw first) of spread 0.05
  mixed,      // one rng.uniform() per instance: below 0.5 clustered, else uniform
  apart,      // clustered, then waypoint 0 drawn again uniform on the square (x, y): with
              // `--depot first` a depot apart from the blobs, as a delivery fleet's often is
  varied,     // one Pcg64::below(3) per instance: 0 uniform, 1 clustered, 2 apart
};
// "uniform" | "clustered" | "mixed" | "apart" | "varied"; else mrta::Error
Distribution parse_distribution(std::string_view name);
std::string_view to_string(Distribution distribution);

// n waypoints of one instance drawn from `distribution` on `rng`'s stream.
// For uniform, exactly uniform_points(n, rng). `drawn` (if given) receives what
// was drawn: uniform, clustered or apart, the side mixed's or varied's draw chose.
Points draw_points(Distribution distribution, int n, Pcg64& rng, Distribution* drawn = nullptr);

}  // namespace mrta
