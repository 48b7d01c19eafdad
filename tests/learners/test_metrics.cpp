// The metrics rows as curve.svg's data: every row, and the best checkpoint at
// the first step with the lowest validation cost (the one best.agent holds).
#include <gtest/gtest.h>

#include "learners/metrics.hpp"

namespace mrta {

TEST(Metrics, TrainingCurveMarksTheFirstLowestValidationAsTheBestCheckpoint) {
  std::vector<MetricsRow> rows;
  for (int step = 1; step <= 6; ++step) {
    MetricsRow row;
    row.step = step;
    row.mean_cost = 10.0 - step;
    row.kmeans_cost = 5.0;
    rows.push_back(row);
  }
  rows[1].validation_cost = 7.0;
  rows[3].validation_cost = 6.0;  // the best, first reached at step 4
  rows[5].validation_cost = 6.0;  // a tie later does not replace it
  const plots::TrainingCurve curve = training_curve(rows, "run");
  EXPECT_EQ(curve.title, "run");
  ASSERT_EQ(curve.points.size(), rows.size());
  EXPECT_DOUBLE_EQ(curve.points[2].step, 3.0);
  EXPECT_DOUBLE_EQ(curve.points[2].training, 7.0);
  EXPECT_FALSE(curve.points[2].validation.has_value());
  EXPECT_DOUBLE_EQ(curve.points[2].kmeans, 5.0);
  ASSERT_TRUE(curve.best.has_value());
  EXPECT_EQ(*curve.best, 3u);
  EXPECT_FALSE(training_curve({rows[0]}, "no validation").best.has_value());
}

}  // namespace mrta
