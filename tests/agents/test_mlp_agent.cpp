#include <gtest/gtest.h>

#include "agent_testing.hpp"
#include "agents/registry.hpp"

namespace mrta {

namespace {

struct Shape {
  std::string name;
  Eigen::Index rows, cols;
  bool operator==(const Shape&) const = default;
};

std::vector<Shape> shapes(Agent& agent) {
  std::vector<Shape> out;
  for (const ParamRef& p : agent.parameters()) out.push_back({p.name, p.value->rows(), p.value->cols()});
  return out;
}

}  // namespace

TEST(MlpAgent, DefaultIsThePapersOneHiddenLayerOf128) {
  const auto agent = make_agent("mlp", {2, 3});
  EXPECT_EQ(shapes(*agent), (std::vector<Shape>{{"mlp.layer0.weight", 2, 128},
                                                {"mlp.layer0.bias", 1, 128},
                                                {"mlp.layer1.weight", 128, 3},
                                                {"mlp.layer1.bias", 1, 3}}));
}

TEST(MlpAgent, LayersAndHiddenSetDepthAndWidth) {
  const auto agent = make_agent("mlp", {2, 4}, {{"layers", "3"}, {"hidden", "16"}});
  EXPECT_EQ(shapes(*agent), (std::vector<Shape>{{"mlp.layer0.weight", 2, 16},
                                                {"mlp.layer0.bias", 1, 16},
                                                {"mlp.layer1.weight", 16, 16},
                                                {"mlp.layer1.bias", 1, 16},
                                                {"mlp.layer2.weight", 16, 16},
                                                {"mlp.layer2.bias", 1, 16},
                                                {"mlp.layer3.weight", 16, 4},
                                                {"mlp.layer3.bias", 1, 4}}));
}

TEST(MlpAgent, EachWaypointIsScoredOnItsOwn) {
  const auto agent = make_agent("mlp", {2, 3}, {{"layers", "2"}, {"hidden", "8"}}, 3);
  test::expect_scores_each_waypoint_alone(*agent, 6);
}

}  // namespace mrta
