#include <gtest/gtest.h>

#include <vector>

#include "env/mt19937.hpp"

namespace mrta {

// Expected values printed once by NumPy 1.24.2 (Debian's python3-numpy):
//   numpy.random.RandomState(seed).random_sample(3)
TEST(Mt19937, MatchesNumpyRandomStateRandomSample) {
  struct Case {
    std::uint32_t seed;
    std::vector<double> values;
  };
  const std::vector<Case> cases = {
      {0, {0.5488135039273248, 0.7151893663724195, 0.6027633760716439}},
      {1, {0.417022004702574, 0.7203244934421581, 0.00011437481734488664}},
      {4294967295u, {0.0976320289940138, 0.9123828453026218, 0.78903530185164}},  // NumPy's largest seed
  };
  for (const Case& c : cases) {
    Mt19937 rng(c.seed);
    for (double expected : c.values) EXPECT_EQ(rng.uniform(), expected) << "seed " << c.seed;
  }
}

// Past the first refill of the 624-word state: numpy.random.RandomState(123).random_sample(1000)[312] and [999].
TEST(Mt19937, MatchesNumpyAcrossStateRefills) {
  Mt19937 rng(123);
  std::vector<double> values(1000);
  for (double& v : values) v = rng.uniform();
  EXPECT_EQ(values[312], 0.29824539331732947);
  EXPECT_EQ(values[999], 0.2948947090182449);
}

// Raw 32-bit outputs: numpy.random.RandomState(5).randint(0, 2**32, size=4, dtype=numpy.uint32).
TEST(Mt19937, RawOutputsMatchNumpy) {
  Mt19937 rng(5);
  for (std::uint32_t expected : {953453411u, 236996814u, 3739766767u, 3570525885u}) EXPECT_EQ(rng(), expected);
}

TEST(Mt19937, SameSeedSameStream) {
  Mt19937 a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    differs |= x != c.uniform();
  }
  EXPECT_TRUE(differs);
}

}  // namespace mrta
