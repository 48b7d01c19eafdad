#include <gtest/gtest.h>

#include <cmath>

#include "learners/frozen_run.hpp"

namespace mrta {

namespace {
MetricsRow row(int step, int robots, double entropy) {
  MetricsRow r;
  r.step = step;
  r.robots = robots;
  r.entropy = entropy;
  r.grad_norm = 3e-4;
  return r;
}

// `learning` rows below log K, then `uniform` rows at log K, K alternating 2 and 5 as an any-K run's do.
std::vector<MetricsRow> run_rows(int learning, int uniform) {
  std::vector<MetricsRow> rows;
  for (int i = 0; i < learning + uniform; ++i) {
    const int k = i % 2 == 0 ? 2 : 5;
    rows.push_back(row(i + 1, k, std::log(static_cast<double>(k)) * (i < learning ? 0.9 : 1.0)));
  }
  return rows;
}
}  // namespace

TEST(FrozenRun, CountsTheWindowsUniformStepsAtEachRowsK) {
  EXPECT_EQ(uniform_steps_in_window({}), 0);
  EXPECT_EQ(uniform_steps_in_window(run_rows(10, 0)), 0);
  EXPECT_EQ(uniform_steps_in_window(run_rows(10, 7)), 7);
  EXPECT_EQ(uniform_steps_in_window(run_rows(0, 500)), frozen_run_window);  // only the last window counts
  EXPECT_EQ(uniform_steps_in_window(run_rows(0, 7)), 7);
  // Just inside and just outside the tolerance.
  auto rows = run_rows(0, 3);
  rows.back().entropy = std::log(2.0) * (uniform_entropy_share + 1e-6);  // the third row: K = 2
  EXPECT_EQ(uniform_steps_in_window(rows), 3);
  rows.back().entropy = std::log(2.0) * (uniform_entropy_share - 1e-6);
  EXPECT_EQ(uniform_steps_in_window(rows), 2);
}

TEST(FrozenRun, OneRobotOrAnUnknownKIsNeverUniform) {
  auto rows = run_rows(0, 5);
  rows.push_back(row(6, 1, 0.0));  // K = 1: entropy 0 = log 1, yet nothing to choose
  rows.push_back(row(7, 0, 0.0));  // an old metrics.csv without the robots column
  EXPECT_EQ(uniform_steps_in_window(rows), 5);
}

TEST(FrozenRun, AWindowMostlyUniformIsFrozenThoughThePolicyTwitches) {
  const FrozenRunCauses none;
  auto rows = run_rows(50, frozen_run_uniform_steps - 1);
  EXPECT_FALSE(frozen_run_warning(rows, none));
  rows.push_back(row(static_cast<int>(rows.size()) + 1, 4, std::log(4.0)));
  const auto warning = frozen_run_warning(rows, none);
  ASSERT_TRUE(warning);
  EXPECT_NE(warning->find("step 240: the policy was uniform in 190 of the last 200 steps"), std::string::npos)
      << *warning;
  EXPECT_NE(warning->find("at K = 4"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("gradient norm 0.0003"), std::string::npos) << *warning;
  // A frozen policy's one-step excursions out of the band (one in twenty here) do not hide it.
  auto twitching = run_rows(0, 400);
  for (std::size_t i = 0; i < twitching.size(); i += 20) twitching[i].entropy *= 0.9;
  EXPECT_TRUE(frozen_run_warning(twitching, none));
  // Eleven in the window are too many.
  twitching[twitching.size() - 5].entropy *= 0.9;
  EXPECT_FALSE(frozen_run_warning(twitching, none));
}

TEST(FrozenRun, NamesOnlyTheCausesThatApply) {
  const auto rows = run_rows(0, frozen_run_window);
  const auto plain = frozen_run_warning(rows, {});
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->find("--entropy"), std::string::npos) << *plain;
  EXPECT_EQ(plain->find("centre"), std::string::npos) << *plain;
  const auto named = frozen_run_warning(rows, {.entropy_bonus = 0.5, .uncentred_fleet = true});
  EXPECT_NE(named->find("the entropy bonus (--entropy 0.5) outweighs the reward"), std::string::npos) << *named;
  EXPECT_NE(named->find("fleet's option centre=1"), std::string::npos) << *named;
  EXPECT_NE(named->find("key_init=small"), std::string::npos) << *named;
  const auto small = frozen_run_warning(rows, {.uncentred_fleet = true, .small_keys = true});
  EXPECT_NE(small->find("fleet's option centre=1"), std::string::npos) << *small;
  EXPECT_EQ(small->find("key_init"), std::string::npos) << *small;
}

}  // namespace mrta
