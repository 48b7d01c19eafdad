#include <gtest/gtest.h>

#include <cmath>

#include "env/error.hpp"
#include "learners/reward.hpp"

namespace mrta {

namespace {
StepResult fake_step(const std::vector<double>& r0, const std::vector<double>& rc, const std::vector<bool>& degenerate) {
  StepResult s;
  for (std::size_t i = 0; i < r0.size(); ++i) {
    Plan p;
    p.cost = r0[i];
    p.degenerate = degenerate[i];
    s.plans.push_back(p);
    MinCutTerms t;
    t.cut = rc[i];
    s.mincut.push_back(t);
    s.terminated.push_back(true);
  }
  return s;
}
}  // namespace

TEST(Rewards, NormalisesR0OverTheBatch) {
  const Rewards r = combine_rewards(fake_step({4, 6, 8, 10}, {0, 0, 0, 0}, {false, false, false, false}), {});
  double mean = 0, sq = 0;
  for (double z : r.z) mean += z;
  for (double z : r.z) sq += z * z;
  EXPECT_NEAR(mean, 0.0, 1e-12);
  EXPECT_NEAR(sq / 4, 1.0, 1e-6);
}

TEST(Rewards, LowerCostAndLowerRcMeanHigherReward) {
  const Rewards r = combine_rewards(fake_step({5, 7}, {-0.5, -0.5}, {false, false}), {});
  EXPECT_GT(r.total[0], r.total[1]);  // the sign that makes gradient ascent lower the cost
  const Rewards c = combine_rewards(fake_step({6, 6}, {-0.9, -0.1}, {false, false}), {});
  EXPECT_GT(c.total[0], c.total[1]);  // better clustering, better reward
  RewardDef as_loss;
  as_loss.mincut_as_loss = true;
  const Rewards l = combine_rewards(fake_step({6, 6}, {-0.9, -0.1}, {false, false}), as_loss);
  EXPECT_EQ(l.total[0], l.total[1]);  // Rc left the reward
}

TEST(Rewards, DegenerateAllocationsGetThePenalty) {
  RewardDef def;
  def.penalty = 10;
  const Rewards r = combine_rewards(fake_step({5, 3}, {0, 0}, {false, true}), def);
  EXPECT_EQ(r.r0[1], 10.0);
  EXPECT_GT(r.total[0], r.total[1]);  // the cheaper-looking degenerate plan is punished
}

TEST(Rewards, EqualCostsGiveFiniteZeroZ) {
  const Rewards r = combine_rewards(fake_step({3, 3, 3}, {0, 0, 0}, {false, false, false}), {});
  for (double z : r.z) EXPECT_EQ(z, 0.0);
  for (double t : r.total) EXPECT_TRUE(std::isfinite(t));
}

TEST(Rewards, LambdaWeighsTheTwoTerms) {
  RewardDef def;
  def.lambda = 0.0;
  const Rewards r = combine_rewards(fake_step({5, 7}, {-1, 0}, {false, false}), def);
  EXPECT_DOUBLE_EQ(r.total[0], -r.z[0]);
  def.lambda = 1.0;
  const Rewards c = combine_rewards(fake_step({5, 7}, {-1, 0}, {false, false}), def);
  EXPECT_DOUBLE_EQ(c.total[0], 1.0);
}

TEST(Rewards, InstanceBaselineComparesEachSampleWithItsInstancesOthers) {
  // Two instances, three samples each: costs around 4 and around 10.
  const auto step = fake_step({3, 4, 5, 9, 10, 14}, {0, 0, 0, 0, 0, 0}, std::vector<bool>(6, false));
  RewardDef def;
  def.lambda = 0;
  def.baseline = Baseline::instance;
  const Rewards r = combine_rewards(step, def, 3);
  const std::vector<double> expected = {-1, 0, 1, -2, -1, 3};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(r.z[i], expected[i]) << i;
    EXPECT_DOUBLE_EQ(r.total[i], -expected[i]) << i;  // the cheaper sample is rewarded
  }
  def.scale_advantage = true;
  const Rewards scaled = combine_rewards(step, def, 3);
  const double sd1 = std::sqrt(2.0 / 3.0), sd2 = std::sqrt(14.0 / 3.0);
  EXPECT_NEAR(scaled.z[0], -1 / sd1, 1e-6);
  EXPECT_NEAR(scaled.z[5], 3 / sd2, 1e-6);
  // The batch baseline over the same rows normalises across both instances.
  def.baseline = Baseline::batch;
  EXPECT_GT(combine_rewards(step, def, 3).z[5], 1.0);
}

TEST(Rewards, InstanceBaselineNeedsWholeGroupsOfTwoOrMoreSamples) {
  const auto step = fake_step({1, 2, 3, 4}, {0, 0, 0, 0}, std::vector<bool>(4, false));
  RewardDef def;
  def.baseline = Baseline::instance;
  EXPECT_THROW(combine_rewards(step, def, 1), Error);
  EXPECT_THROW(combine_rewards(step, def, 3), Error);
  EXPECT_NO_THROW(combine_rewards(step, def, 2));
  EXPECT_EQ(parse_baseline("instance"), Baseline::instance);
  EXPECT_THROW(parse_baseline("pomo"), Error);
}

}  // namespace mrta
