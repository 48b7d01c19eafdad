#include <gtest/gtest.h>

#include <set>

#include "env/rng.hpp"

namespace mrta {

// numpy.random.default_rng(1234).random((3, 2)), flattened.
TEST(Pcg64, MatchesNumpyDefaultRngSeed1234) {
  Pcg64 rng(1234);
  const double expected[] = {0.9766997666981422, 0.3801957350196178, 0.9232462337639554,
                             0.2616924238635442, 0.31909705841419755, 0.11809123296664281};
  for (double e : expected) EXPECT_EQ(rng.uniform(), e);
}

// numpy.random.default_rng(0).random(4).
TEST(Pcg64, MatchesNumpyDefaultRngSeed0) {
  Pcg64 rng(0);
  const double expected[] = {0.6369616873214543, 0.2697867137638703, 0.04097352393619469, 0.016527635528529094};
  for (double e : expected) EXPECT_EQ(rng.uniform(), e);
}

TEST(Pcg64, StateRoundTripContinuesTheStream) {
  Pcg64 a(42);
  for (int i = 0; i < 5; ++i) a();
  Pcg64 b(7);
  b.set_state(a.state());
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a(), b());
}

TEST(Pcg64, BelowStaysInRangeAndCoversIt) {
  Pcg64 rng(3);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const auto v = rng.below(7);
    ASSERT_LT(v, 7u);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 7u);
}

TEST(Pcg64, NormalHasUnitMomentsRoughly) {
  Pcg64 rng(5);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0, 0.05);
}

TEST(DeriveSeed, StreamsDifferByIndexAndSeed) {
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
  EXPECT_EQ(derive_seed(9, 4), derive_seed(9, 4));
}

}  // namespace mrta
