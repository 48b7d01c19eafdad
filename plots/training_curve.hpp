// curve.svg: a training run's cost against step. Three lines: the training
// cost (of each sampled batch; from 200 steps on, its trailing mean over a
// hundredth of the run, the raw steps faint behind it), the greedy validation
// cost, and kmeans on the same validation set (dashed); a marker on the best
// checkpoint. Each line is
// labelled at its end with its last value, the labels spread apart so they
// never overprint, so the picture reads without a legend lookup.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mrta::plots {

struct CurvePoint {
  double step = 0;                    // the update's index
  double training = 0;                // cost of the sampled batch
  std::optional<double> validation;   // greedy validation cost, when evaluated at this step
  double kmeans = 0;                  // kmeans on the validation set
};

struct TrainingCurve {
  std::string title;
  std::string cost_label = "cost (mean R0, unit square)";  // the y axis title, with units
  std::vector<CurvePoint> points;     // in step order
  std::optional<std::size_t> best;    // index into points of the best checkpoint (it has a validation cost)
};

std::string training_curve_svg(const TrainingCurve& curve);

}  // namespace mrta::plots
