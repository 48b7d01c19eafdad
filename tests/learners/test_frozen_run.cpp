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

TEST(FrozenRun, CountsTheTrailingUniformStepsOfEachRowsK) {
  EXPECT_EQ(uniform_policy_steps({}), 0);
  EXPECT_EQ(uniform_policy_steps(run_rows(10, 0)), 0);
  EXPECT_EQ(uniform_policy_steps(run_rows(10, 7)), 7);
  EXPECT_EQ(uniform_policy_steps(run_rows(0, 7)), 7);
  // Just inside and just outside the tolerance.
  auto rows = run_rows(0, 3);
  rows.back().entropy = std::log(2.0) * (uniform_entropy_share + 1e-6);  // the third row: K = 2
  EXPECT_EQ(uniform_policy_steps(rows), 3);
  rows.back().entropy = std::log(2.0) * (uniform_entropy_share - 1e-6);
  EXPECT_EQ(uniform_policy_steps(rows), 0);
}

TEST(FrozenRun, OneRobotOrAnUnknownKIsNeverUniform) {
  auto rows = run_rows(0, 5);
  rows.push_back(row(6, 1, 0.0));  // K = 1: entropy 0 = log 1, yet nothing to choose
  EXPECT_EQ(uniform_policy_steps(rows), 0);
  rows.back() = row(6, 0, 0.0);  // an old metrics.csv without the robots column
  EXPECT_EQ(uniform_policy_steps(rows), 0);
}

TEST(FrozenRun, WarnsOnceWhenTheWindowFillsAndAgainOnlyAfterTheRunMoved) {
  auto rows = run_rows(50, frozen_run_window - 1);
  EXPECT_FALSE(frozen_run_warning(rows, 0.0));
  rows.push_back(row(static_cast<int>(rows.size()) + 1, 4, std::log(4.0)));
  const auto warning = frozen_run_warning(rows, 0.0);
  ASSERT_TRUE(warning);
  EXPECT_NE(warning->find("step 250: the policy has been uniform for 200 steps"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("at K = 4"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("gradient norm 0.0003"), std::string::npos) << *warning;
  EXPECT_EQ(warning->find("--entropy"), std::string::npos) << *warning;  // no bonus, so not named as a cause
  EXPECT_NE(frozen_run_warning(rows, 0.5)->find("the entropy bonus (--entropy 0.5) outweighs the reward"),
            std::string::npos);
  rows.push_back(row(static_cast<int>(rows.size()) + 1, 4, std::log(4.0)));
  EXPECT_FALSE(frozen_run_warning(rows, 0.0));  // the same frozen stretch
  rows.push_back(row(static_cast<int>(rows.size()) + 1, 4, 0.5));
  for (int i = 0; i < frozen_run_window; ++i) rows.push_back(row(static_cast<int>(rows.size()) + 1, 4, std::log(4.0)));
  EXPECT_TRUE(frozen_run_warning(rows, 0.0));  // a second stretch after the policy moved
}

}  // namespace mrta
