// Command-line mistakes: one format ("mrta: error: <subcommand>: <problem>;
// see `mrta <subcommand> --help`"), exit code 2, and the nearest known name
// for a mistyped option or subcommand.
#include <gtest/gtest.h>

#include <algorithm>

#include "cli/parse_errors.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
using test::run_cli;

struct Case {
  std::string args;     // the command line after `mrta`
  std::string message;  // a part of stderr, which must be exactly one line
};

void expect_errors(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
}
}  // namespace

TEST(ParseErrors, ClosestNameIsAPrefixOrWithinTwoEdits) {
  const std::vector<std::string> options = {"--robots", "--random", "--seed", "--samples", "--objective", "-k"};
  EXPECT_EQ(cli::closest_name("--robot", options), "--robots");
  EXPECT_EQ(cli::closest_name("--ojective", options), "--objective");
  EXPECT_EQ(cli::closest_name("--rboots", options), "--robots");  // two neighbours swapped: one edit
  EXPECT_EQ(cli::closest_name("--sam", options), "--samples");    // the only name it starts
  EXPECT_EQ(cli::closest_name("--r", options), std::nullopt);     // starts two names, near none
  EXPECT_EQ(cli::closest_name("--xyz", options), std::nullopt);
  EXPECT_EQ(cli::closest_name("--", options), std::nullopt);
  EXPECT_EQ(cli::closest_name("--robots", options), std::nullopt);  // itself is no suggestion
  EXPECT_EQ(cli::closest_name("solv", {"generate", "solve", "train"}), "solve");
}

TEST(ParseErrors, UnknownOptionsAndSubcommandsGetASuggestion) {
  expect_errors({
      {"solve --random 10 --robot 3", "mrta: error: solve: unknown option --robot (did you mean --robots?); see `mrta solve --help`"},
      {"solve --random 10 --robots=3 --ojective=max", "solve: unknown option --ojective (did you mean --objective?)"},
      {"solv --robots 3", "mrta: error: unknown subcommand 'solv' (did you mean solve?); see `mrta --help`"},
      {"plot curv --metrics m.csv", "mrta: error: plot: unknown subcommand 'curv' (did you mean curve?)"},
      // A mistyped option comes first, even when it leaves a required one missing.
      {"plot curve --metric m.csv --out c.svg", "plot curve: unknown option --metric (did you mean --metrics?)"},
      {"bench paper --quik", "bench: unknown option --quik (did you mean --quick?)"},
      {"solve --random 10 --frobnicate", "solve: unknown option --frobnicate; see `mrta solve --help`"},
      {"solve --random 5 extra", "solve: unexpected argument 'extra'"},
  });
}

TEST(ParseErrors, EveryOtherParseErrorHasTheSameFormat) {
  expect_errors({
      {"", "mrta: error: a subcommand is required: generate, solve, train"},
      {"plot", "mrta: error: plot: a subcommand is required: curve, bench or routes; see `mrta plot --help`"},
      {"solve --random 10 --robots abc", "mrta: error: solve: could not convert: --robots = abc"},
      {"solve --random 20 --robots 3 --samples -1", "mrta: error: solve: --samples: -1 is below 0; see"},
      {"generate --random 0 --out x.json", "mrta: error: generate: --random: 0 is not above 0"},
      {"bench paper --search-runs 0", "mrta: error: bench: --search-runs: 0 is outside 1 to 1000"},
      {"plot bench --table t.csv --out t.svg --view bars", "mrta: error: plot bench: --view: bars not in {gap,cost}"},
      {"plot curve --out c.svg", "mrta: error: plot curve: --metrics is required"},
  });
  // Help and version are not errors.
  EXPECT_EQ(run_cli("--version").exit_code, 0);
  EXPECT_EQ(run_cli("solve --help").exit_code, 0);
}

}  // namespace mrta
