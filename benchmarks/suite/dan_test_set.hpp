// DAN's test set (Cao et al., "DAN: Decentralized Attention-based Neural
// Network for the MinMax Multiple Traveling Salesman Problem", DARS 2022;
// marmotlab/DAN, test.py and env.py), reproduced bit for bit: the instances
// of its Table 1 and of every later paper that reuses them.
//
// Instance i (0 <= i < 500) of size n: after numpy.random.seed(i), the depot
// is numpy.random.rand(1, 1, 2), then the n - 1 targets numpy.random.rand(1, n - 1, 2);
// n counts the depot. DAN stores the values as float32 (torch.FloatTensor), so
// each coordinate here is the double rounded to float and back. Waypoint 0 is
// the depot; coordinates are in the unit square, the instance's own units.
#pragma once

#include "env/instance.hpp"

namespace mrta::bench {

inline constexpr int dan_test_size = 500;  // test.py's test_size

// n >= 2 waypoints (the depot and n - 1 targets), 0 <= index < dan_test_size;
// else mrta::Error. Name: "dan-n<n>-i<index>".
Instance dan_instance(int n, int index);

}  // namespace mrta::bench
