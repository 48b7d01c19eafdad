#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "agents/registry.hpp"
#include "env/features.hpp"
#include "env/error.hpp"
#include "test_support.hpp"

namespace mrta {

TEST(AgentRegistry, KnowsThePaperAgentsAndTheWorkedExample) {
  const auto names = agent_names();
  for (const char* name : {"linear", "mlp", "moe"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  for (const auto& name : names) {
    const AgentSpec& spec = agent_spec(name);
    EXPECT_EQ(spec.name, name);
    EXPECT_FALSE(spec.summary.empty()) << name;
    for (const OptionSpec& option : spec.options) EXPECT_FALSE(option.description.empty()) << name << "." << option.key;
  }
}

TEST(AgentRegistry, UnknownNameListsTheKnownOnes) {
  const std::string message = test::error_of([] { make_agent("transformer", {}); });
  EXPECT_NE(message.find("'transformer'"), std::string::npos) << message;
  for (const auto& name : agent_names()) EXPECT_NE(message.find(name), std::string::npos) << message;
  EXPECT_EQ(test::error_of([] { agent_spec("transformer"); }), message);
}

TEST(AgentRegistry, UnknownOrMalformedOptionsAreErrorsNamingThem) {
  std::string message = test::error_of([] { make_agent("mlp", {}, {{"hiden", "64"}}); });
  EXPECT_NE(message.find("'hiden'"), std::string::npos) << message;
  EXPECT_NE(message.find("hidden"), std::string::npos) << message;
  message = test::error_of([] { make_agent("moe", {}, {{"experts", "three"}}); });
  EXPECT_NE(message.find("experts='three'"), std::string::npos) << message;
  message = test::error_of([] { make_agent("mlp", {}, {{"layers", "0"}}); });
  EXPECT_NE(message.find("layers='0'"), std::string::npos) << message;
  message = test::error_of([] { make_agent("linear", {}, {{"hidden", "8"}}); });
  EXPECT_NE(message.find("'hidden'"), std::string::npos) << message;
}

TEST(AgentRegistry, BadDimsAreErrors) {
  // linear has no `features` option, so its F is the caller's.
  for (const AgentDims dims : {AgentDims{0, 3}, AgentDims{2, 0}, AgentDims{2, -1}, AgentDims{2, max_robots + 1},
                               AgentDims{max_features + 1, 3}}) {
    const std::string message = test::error_of([&] { make_agent("linear", dims); });
    EXPECT_NE(message.find("features=" + std::to_string(dims.features) + ", robots=" + std::to_string(dims.robots)),
              std::string::npos)
        << message;
  }
}

TEST(AgentRegistry, TheFeaturesOptionSetsFAndAnyKAgentsTakeNoFixedK) {
  EXPECT_EQ(make_agent("mlp", {5, 3})->dims().features, 2);  // xy, whatever the caller said
  EXPECT_EQ(make_agent("mlp", {2, 3}, {{"features", "relative"}})->dims().features, feature_count(WaypointLayout::relative));
  EXPECT_NE(test::error_of([] { make_agent("mlp", {2, 3}, {{"features", "polar"}}); }).find("polar"), std::string::npos);
  const auto fleet = make_agent("fleet", {2, 3});
  EXPECT_TRUE(fleet->any_robots());
  EXPECT_EQ(fleet->dims().robots, 0);
  EXPECT_EQ(fleet->dims().robot_features, robot_feature_count());
  EXPECT_EQ(fleet->waypoint_layout(), WaypointLayout::relative);
  EXPECT_EQ(make_agent("moe", {2, 3})->dims().robot_features, 0);
}

TEST(AgentRegistry, EveryAgentBuildsWithItsDefaultsAndRecordsThem) {
  for (const auto& name : agent_names()) {
    const auto agent = make_agent(name, {2, 4});
    const AgentSpec& spec = agent_spec(name);
    EXPECT_EQ(agent->name(), name);
    EXPECT_EQ(agent->dims().features, feature_count(agent->waypoint_layout()));
    EXPECT_EQ(agent->dims().robots, spec.any_robots ? 0 : 4);
    ASSERT_EQ(agent->options().size(), spec.options.size()) << name;
    for (const OptionSpec& option : spec.options)
      EXPECT_EQ(agent->options().at(std::string(option.key)), option.default_value) << name;
  }
  EXPECT_EQ(make_agent("mlp", {}, {{"hidden", "64"}})->options().at("hidden"), "64");
}

}  // namespace mrta

namespace mrta {

TEST(AgentRegistry, AnAgentRegisteredAtRunTimeIsMadeByNameLikeTheBuiltInOnes) {
  // The linear agent's spec under another name stands in for an agent defined outside mrta.
  static const AgentSpec copy = [] {
    AgentSpec spec = agent_spec("linear");
    spec.name = "linear-registered-by-a-test";
    return spec;
  }();
  register_agent(copy);
  const auto names = agent_names();
  EXPECT_EQ(names.back(), "linear-registered-by-a-test");
  const auto agent = make_agent("linear-registered-by-a-test", {2, 3}, {}, 7);
  EXPECT_EQ(agent->dims().robots, 3);
  EXPECT_NE(test::error_of([] { register_agent(copy); }).find("exists already"), std::string::npos);
  EXPECT_NE(test::error_of([] { register_agent(AgentSpec{}); }).find("needs a name"), std::string::npos);
  static const AgentSpec no_make{"no-make", "an agent without a make function", {}, nullptr};
  EXPECT_NE(test::error_of([] { register_agent(no_make); }).find("no make function"), std::string::npos);
}

}  // namespace mrta
