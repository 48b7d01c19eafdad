#include "learners/metrics.hpp"

#include <fmt/format.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "env/error.hpp"
#include "env/text_parse.hpp"

namespace mrta {

namespace {
constexpr const char* old_header =
    "step,mean_cost,degenerate_rate,mean_rc,loss,entropy,grad_norm,validation_cost,validation_degenerate_rate,"
    "kmeans_cost,steps_per_second";
constexpr int old_columns = 11;
constexpr const char* header =
    "step,mean_cost,degenerate_rate,mean_rc,loss,entropy,grad_norm,validation_cost,validation_degenerate_rate,"
    "kmeans_cost,steps_per_second,robots,waypoints,lr";

// Shortest text that reads back to the same double, so a resumed run's CSV matches a straight one.
std::string number(double value) { return fmt::format("{}", value); }
std::string optional_number(const std::optional<double>& value) { return value ? number(*value) : ""; }
}  // namespace

std::string metrics_csv(const std::vector<MetricsRow>& rows) {
  std::string out = std::string(header) + "\n";
  for (const auto& r : rows)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.step, number(r.mean_cost),
                       number(r.degenerate_rate), number(r.mean_rc), number(r.loss), number(r.entropy),
                       number(r.grad_norm), optional_number(r.validation_cost),
                       optional_number(r.validation_degenerate_rate), number(r.kmeans_cost),
                       number(r.steps_per_second), r.robots, r.waypoints, number(r.lr));
  return out;
}

std::vector<MetricsRow> read_metrics_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line) || (line != header && line != old_header))
    throw Error(path.string() + " line 1: not an mrta metrics.csv header");
  const int columns = line == header ? old_columns + 3 : old_columns;
  std::vector<MetricsRow> rows;
  for (int line_number = 2; std::getline(in, line); ++line_number) {
    std::vector<std::string> fields;
    std::stringstream split(line);
    for (std::string field; std::getline(split, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    const auto where = path.string() + " line " + std::to_string(line_number);
    if (static_cast<int>(fields.size()) != columns)
      throw Error(where + ": expected " + std::to_string(columns) + " fields, got " + std::to_string(fields.size()));
    // Strict: finite numbers, and whole numbers in range where an int holds them.
    auto parse = [&](const std::string& field, const char* column) {
      return text::require_double(field, path.string(), line_number, column);
    };
    auto parse_optional = [&](const std::string& field, const char* column) -> std::optional<double> {
      if (field.empty()) return std::nullopt;
      return parse(field, column);
    };
    auto parse_count = [&](const std::string& field, const char* column) {
      return text::require_count(field, path.string(), line_number, column, std::numeric_limits<int>::max());
    };
    MetricsRow r;
    r.step = parse_count(fields[0], "step");
    r.mean_cost = parse(fields[1], "mean_cost");
    r.degenerate_rate = parse(fields[2], "degenerate_rate");
    r.mean_rc = parse(fields[3], "mean_rc");
    r.loss = parse(fields[4], "loss");
    r.entropy = parse(fields[5], "entropy");
    r.grad_norm = parse(fields[6], "grad_norm");
    r.validation_cost = parse_optional(fields[7], "validation_cost");
    r.validation_degenerate_rate = parse_optional(fields[8], "validation_degenerate_rate");
    r.kmeans_cost = parse(fields[9], "kmeans_cost");
    r.steps_per_second = parse(fields[10], "steps_per_second");
    if (columns > old_columns) {
      r.robots = parse_count(fields[11], "robots");
      r.waypoints = parse_count(fields[12], "waypoints");
      r.lr = parse(fields[13], "lr");
    }
    rows.push_back(r);
  }
  return rows;
}

plots::TrainingCurve training_curve(const std::vector<MetricsRow>& rows, const std::string& title) {
  plots::TrainingCurve curve;
  curve.title = title;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const MetricsRow& r = rows[i];
    curve.points.push_back({static_cast<double>(r.step), r.mean_cost, r.validation_cost, r.kmeans_cost});
    if (r.validation_cost && (!curve.best || *r.validation_cost < *rows[*curve.best].validation_cost)) curve.best = i;
  }
  return curve;
}

}  // namespace mrta
