// curve.svg: training cost (mean R0 of each sampled batch), greedy validation
// cost, and kmeans on the same validation set, against step. Labels sit at
// the ends of the lines, so the picture reads without a legend lookup.
#pragma once

#include <string>
#include <vector>

#include "learners/metrics.hpp"

namespace mrta {

std::string training_curve_svg(const std::vector<MetricsRow>& rows, const std::string& title);

}  // namespace mrta
