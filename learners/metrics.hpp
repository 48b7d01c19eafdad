// Training metrics: one row per step, written as metrics.csv.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "plots/training_curve.hpp"

namespace mrta {

struct MetricsRow {
  int step = 0;                             // 1-based update index
  // Costs are mean R0 in unit-square units with a degenerate plan counted at the
  // penalty p, the quantity training minimises.
  double mean_cost = 0.0;                   // of the sampled batch
  double degenerate_rate = 0.0;             // share of the batch's allocations that were degenerate
  double mean_rc = 0.0;                     // mean Rc on the policy's probabilities
  double loss = 0.0;                        // the surrogate loss minimised
  double entropy = 0.0;                     // mean per-waypoint policy entropy, nats
  double grad_norm = 0.0;                   // global gradient norm before clipping
  std::optional<double> validation_cost;    // greedy decoding of the validation set, when evaluated
  std::optional<double> validation_degenerate_rate;
  double kmeans_cost = 0.0;                 // kmeans on the same validation set
  double steps_per_second = 0.0;            // wall-clock throughput of this step
  int robots = 0;                           // K of this step's instances
  int waypoints = 0;                        // N of this step's instances
  double lr = 0.0;                          // the learning rate of this step's update
};

// The CSV header and row format, columns in MetricsRow order.
std::string metrics_csv(const std::vector<MetricsRow>& rows);
// Reads a metrics.csv written by metrics_csv (or by a build from before the robots, waypoints
// and lr columns: those read as 0); malformed: mrta::Error naming the file and line.
std::vector<MetricsRow> read_metrics_csv(const std::filesystem::path& path);

// The rows as the picture of curve.svg (plots/training_curve.hpp), with the
// best checkpoint marked: the first step with the lowest validation cost, the
// weights checkpoints/best.agent holds.
plots::TrainingCurve training_curve(const std::vector<MetricsRow>& rows, const std::string& title);

}  // namespace mrta
