#include <gtest/gtest.h>

#include "agent_testing.hpp"
#include "agents/registry.hpp"

namespace mrta {

TEST(LinearAgent, LogitsAreOneLinearLayerPerWaypoint) {
  const auto agent = make_agent("linear", {2, 3}, {}, 4);
  const auto params = agent->parameters();
  ASSERT_EQ(params.size(), 2u);
  EXPECT_EQ(params[0].name, "linear.weight");
  EXPECT_EQ(params[0].value->rows(), 2);
  EXPECT_EQ(params[0].value->cols(), 3);
  EXPECT_EQ(params[1].name, "linear.bias");
  Pcg64 rng(1);
  *params[1].value = test::random_matrix(1, 3, rng);
  const Batch obs = test::random_observation(2, 5, 2, rng);
  const RowMatrix expected = (obs.data * *params[0].value).rowwise() + params[1].value->row(0);
  EXPECT_TRUE(agent->forward(obs).data.isApprox(expected, 1e-14));
}

}  // namespace mrta
