// What a model was trained for (agents/trained_for.hpp): its JSON record and the fit check.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "agents/trained_for.hpp"
#include "env/error.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
TrainedFor minmax_depot() {
  TrainedFor r;
  r.objective = Objective::max;
  r.depot = DepotKind::shared;
  r.robots_min = 2;
  r.robots_max = 10;
  r.waypoints_min = 20;
  r.waypoints_max = 100;
  r.distribution = "mixed";
  return r;
}
}  // namespace

TEST(TrainedFor, RoundTripsThroughJsonAndReadsForPeople) {
  const TrainedFor r = minmax_depot();
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j["depot"], "first");
  EXPECT_EQ(j["robots"], nlohmann::json::array({2, 10}));
  EXPECT_EQ(trained_for_from_json(j, "x"), r);
  EXPECT_EQ(describe(r), "max, a shared depot, K 2..10, N 20..100, mixed");
}

TEST(TrainedFor, BadRecordsNameTheSource) {
  nlohmann::json j = to_json(minmax_depot());
  j["robots"] = {10, 2};
  EXPECT_NE(test::error_of([&] { trained_for_from_json(j, "model.agent"); }).find("model.agent"), std::string::npos);
  j = to_json(minmax_depot());
  j["depot"] = "dock";
  EXPECT_NE(test::error_of([&] { trained_for_from_json(j, "m"); }).find("unknown depot"), std::string::npos);
  j.erase("objective");
  EXPECT_THROW(trained_for_from_json(j, "m"), Error);
}

TEST(TrainedFor, DepotKindAndKAreErrorsTheRestWarnings) {
  const TrainedFor r = minmax_depot();
  ProblemDef fits;
  fits.robots = 5;
  fits.objective = Objective::max;
  fits.depot = DepotKind::shared;
  fits.depot_index = 3;  // any depot index: the features mark it
  EXPECT_TRUE(check_fit(r, fits, 50).errors.empty());
  EXPECT_TRUE(check_fit(r, fits, 50).warnings.empty());

  ProblemDef free = fits;
  free.depot = DepotKind::none;
  EXPECT_EQ(check_fit(r, free, 50).errors.size(), 1u);
  ProblemDef many = fits;
  many.robots = 20;
  EXPECT_NE(check_fit(r, many, 50).errors.at(0).find("K 2..10"), std::string::npos);

  ProblemDef sum = fits;
  sum.objective = Objective::sum;
  const FitCheck soft = check_fit(r, sum, 200);
  EXPECT_TRUE(soft.errors.empty());
  ASSERT_EQ(soft.warnings.size(), 2u);  // the objective and N
  EXPECT_NE(soft.warnings[1].find("N = 200"), std::string::npos);
}

}  // namespace mrta
