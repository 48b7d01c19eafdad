// Instance families of `mrta bench shift`: the shapes a fleet's user brings
// that no shipped model was trained on, next to the two it was (uniform and
// clustered, both with the depot drawn like any waypoint, as `mrta train
// --depot first` draws them).
//
// Every instance has n waypoints in the unit square (instance units = unit
// square units); waypoint 0 is the shared depot and n counts it, as in DAN's
// test set. One Pcg64(seed) stream per instance, drawn in the order the
// family's comment gives, so instance (family, n, seed) is the same everywhere.
//
//   uniform        depot and targets uniform (the training's uniform half)
//   clustered      2..8 Gaussian blobs of spread 0.05, depot drawn among them
//                  (the training's clustered half: env/generators.hpp's draw_points)
//   corner-depot   uniform targets, depot at (0, 0): a dock at the edge of the site
//   central-depot  uniform targets, depot at (0.5, 0.5)
//   strip          depot and targets uniform on [0, 1) x [0, 0.25): a 4:1 corridor
//   ring           targets on the annulus of radii 0.4..0.5 around (0.5, 0.5),
//                  uniform in angle and radius, depot at its centre: a perimeter patrol
//   aisles         targets on five aisles, y = 0.1, 0.3, .., 0.9, x uniform on
//                  [0.1, 1); depot at (0, 0.5) on the wall beside them: a warehouse
//   remote-depot   three blobs of spread 0.05 with centres uniform on [0.5, 1)²,
//                  depot at (0, 0): deliveries from outside town
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "env/instance.hpp"

namespace mrta::bench {

// The family names above, in that order.
const std::vector<std::string>& shift_family_names();

// Instance `seed` of `family` with n waypoints. Unknown family (naming the
// known ones) or n < 2 (a depot and one target): mrta::Error.
// Name: "<family>-n<n>-s<seed>".
Instance shift_instance(const std::string& family, int n, std::uint64_t seed);

}  // namespace mrta::bench
