#include <gtest/gtest.h>

#include "agents/options.hpp"
#include "env/error.hpp"

namespace mrta {

namespace {

constexpr OptionSpec specs[] = {{"hidden", "128", "width"}, {"layers", "1", "depth"}};

// Runs `f`, expecting an mrta::Error whose message contains every one of `parts`.
template <class F>
void expect_error(F f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    for (const auto& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(AgentOptions, ParsesKeyValueLists) {
  EXPECT_TRUE(parse_agent_options("").empty());
  EXPECT_TRUE(parse_agent_options("  ").empty());
  EXPECT_EQ(parse_agent_options("hidden=64"), (AgentOptions{{"hidden", "64"}}));
  EXPECT_EQ(parse_agent_options(" hidden = 64 , layers=3"), (AgentOptions{{"hidden", "64"}, {"layers", "3"}}));
}

TEST(AgentOptions, MalformedListsNameTheItem) {
  expect_error([] { parse_agent_options("hidden"); }, {"'hidden'", "key=value"});
  expect_error([] { parse_agent_options("=3"); }, {"'=3'", "key=value"});
  expect_error([] { parse_agent_options("hidden=3,"); }, {"key=value"});
  expect_error([] { parse_agent_options("hidden=3,hidden=4"); }, {"'hidden'", "twice"});
}

TEST(AgentOptions, ResolveFillsDefaultsAndKeepsGivenValues) {
  EXPECT_EQ(resolve_options("mlp", specs, {}), (AgentOptions{{"hidden", "128"}, {"layers", "1"}}));
  EXPECT_EQ(resolve_options("mlp", specs, {{"layers", "3"}}), (AgentOptions{{"hidden", "128"}, {"layers", "3"}}));
}

// `centre` came later: a file without it meant "0", a new run spells out its "1".
constexpr OptionSpec later_specs[] = {{"hidden", "128", "width"}, {"centre", "1", "later option", "0"}};

TEST(AgentOptions, AKeyAddedLaterIsItsLegacyValueInOlderFilesAndSpelledOutInNewOnes) {
  EXPECT_EQ(with_legacy_values(later_specs, {{"hidden", "8"}}), (AgentOptions{{"hidden", "8"}, {"centre", "0"}}));
  EXPECT_EQ(with_legacy_values(later_specs, {{"centre", "1"}}), (AgentOptions{{"centre", "1"}}));
  EXPECT_EQ(with_pinned_values(later_specs, {}), (AgentOptions{{"centre", "1"}}));
  EXPECT_EQ(with_pinned_values(later_specs, {{"centre", "0"}}), (AgentOptions{{"centre", "0"}}));
  // Options without a legacy value are left to resolve_options' defaults.
  EXPECT_EQ(with_legacy_values(specs, {}), AgentOptions{});
  EXPECT_EQ(with_pinned_values(specs, {}), AgentOptions{});
}

TEST(AgentOptions, UnknownKeyNamesItAndTheKnownOnes) {
  expect_error([] { resolve_options("mlp", specs, {{"hiden", "3"}}); }, {"'mlp'", "'hiden'", "hidden, layers"});
  expect_error([] { resolve_options("linear", {}, {{"hidden", "3"}}); }, {"'linear'", "'hidden'", "no options"});
}

TEST(AgentOptions, IntegersAreParsedStrictlyAndRangeChecked) {
  EXPECT_EQ(int_option("mlp", {{"hidden", "64"}}, "hidden", 1, 4096), 64);
  EXPECT_EQ(int_option("mlp", {{"hidden", "4096"}}, "hidden", 1, 4096), 4096);
  for (const char* bad : {"", "abc", "12x", "1.5", " 3", "0", "-2", "4097", "99999999999"})
    expect_error([&] { int_option("mlp", {{"hidden", bad}}, "hidden", 1, 4096); },
                 {"'mlp'", "hidden='" + std::string(bad) + "'", "[1, 4096]"});
  expect_error([] { int_option("mlp", {}, "hidden", 1, 4096); }, {"hidden", "missing"});
}

}  // namespace mrta
