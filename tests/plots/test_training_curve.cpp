// curve.svg: the end labels of lines that end together never overprint, the
// best checkpoint is marked, and an empty run still draws.
#include <gtest/gtest.h>

#include <algorithm>

#include "plots/svg_testing.hpp"
#include "plots/training_curve.hpp"

namespace mrta {

namespace {
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The y of every end label, in file order.
std::vector<double> end_label_ys(const std::string& svg) {
  std::vector<double> ys;
  for (auto at = svg.find("class=\"end-label\""); at != std::string::npos; at = svg.find("class=\"end-label\"", at + 1))
    ys.push_back(std::stod(svg.substr(svg.find(" y=\"", at) + 4)));
  return ys;
}

plots::TrainingCurve curve_ending_together() {
  plots::TrainingCurve curve;
  curve.title = "moe N=50 K=3 (sum)";
  for (int step = 1; step <= 40; ++step)
    curve.points.push_back({static_cast<double>(step), 8.0 - 0.0336 * step,
                            step % 10 == 0 ? std::optional<double>(7.9 - 0.031 * step) : std::nullopt, 6.7});
  // As in the report: training 6.655 and validation 6.660 at the last step, kmeans 6.700.
  curve.points.back().training = 6.655;
  curve.points.back().validation = 6.660;
  curve.best = 29;  // step 30
  return curve;
}
}  // namespace

TEST(TrainingCurve, EndLabelsOfLinesEndingTogetherDoNotOverprint) {
  const std::string svg = plots::training_curve_svg(curve_ending_together());
  EXPECT_TRUE(test::well_formed_svg(svg));
  for (const char* label : {"training 6.655", "validation 6.660", "kmeans 6.700"}) EXPECT_TRUE(contains(svg, label)) << label;
  std::vector<double> ys = end_label_ys(svg);
  ASSERT_EQ(ys.size(), 3u);
  std::sort(ys.begin(), ys.end());
  for (std::size_t i = 1; i < ys.size(); ++i) EXPECT_GE(ys[i] - ys[i - 1], 14.0) << i;
}

TEST(TrainingCurve, MarksTheBestCheckpointOnTheValidationLine) {
  const plots::TrainingCurve curve = curve_ending_together();
  const std::string svg = plots::training_curve_svg(curve);
  EXPECT_TRUE(contains(svg, "class=\"best\""));
  EXPECT_TRUE(contains(svg, "best.agent: step 30, 6.970"));
  plots::TrainingCurve none = curve;
  none.best.reset();
  EXPECT_FALSE(contains(plots::training_curve_svg(none), "class=\"best\""));
}

TEST(TrainingCurve, ALongNoisyRunDrawsItsTrailingMeanAndScalesToIt) {
  plots::TrainingCurve curve;
  curve.title = "fleet N=20..100 K=2..10";
  // 1000 steps alternating 2 and 4 (mean 3), one spike of 100, validation 2.5, kmeans 2.6.
  for (int step = 1; step <= 1000; ++step)
    curve.points.push_back({static_cast<double>(step), step == 500 ? 100.0 : step % 2 ? 2.0 : 4.0,
                            step % 100 == 0 ? std::optional<double>(2.5) : std::nullopt, 2.6});
  const std::string svg = plots::training_curve_svg(curve);
  EXPECT_TRUE(test::well_formed_svg(svg));
  EXPECT_TRUE(contains(svg, "class=\"training-steps\"")) << "the raw steps";
  EXPECT_TRUE(contains(svg, "training 3.000 (mean of 10)")) << "the trend's last value";
  // The y axis follows the trend (about 2.5 to 12.7 around the spike's window), not the spike at 100.
  EXPECT_FALSE(contains(svg, ">100<"));
  EXPECT_FALSE(contains(svg, ">50<"));
}

TEST(TrainingCurve, NoStepsYetStillDraws) {
  plots::TrainingCurve empty;
  empty.title = "run";
  const std::string svg = plots::training_curve_svg(empty);
  EXPECT_TRUE(test::well_formed_svg(svg));
  EXPECT_TRUE(contains(svg, "no steps yet"));
}

}  // namespace mrta
