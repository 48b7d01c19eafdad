// CSV instances: one "x,y" row per waypoint, an optional header row first.
#include <array>
#include <vector>

#include "env/load_points.hpp"
#include "env/loaders.hpp"
#include "env/text_parse.hpp"

namespace mrta {

namespace {
// A header is a first row where no field is a number, or even a spelt-out
// NaN/infinity (a row "nan,nan" is bad data, not column names).
bool is_header(const std::vector<std::string_view>& fields) {
  double ignored = 0.0;
  for (const std::string_view field : fields)
    if (field.empty() || text::parse_double(field, ignored) != text::NumberStatus::not_a_number) return false;
  return true;
}
}  // namespace

Points load_csv_points(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::string content = text::read_file(path);
  const auto lines = text::split_lines(content);

  std::vector<std::array<double, 2>> rows;
  bool first = true;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    const std::string_view row = text::trim(lines[i]);
    if (row.empty()) continue;
    const auto fields = text::split_on(row, ',');
    const bool header = first && is_header(fields);
    first = false;
    const std::string count = std::to_string(fields.size());
    if (header && fields.size() != 2) text::fail(source, line, "header has " + count + " fields, expected 2 (x,y)");
    if (header) continue;
    if (fields.size() != 2) text::fail(source, line, "expected 2 fields (x,y), got " + count);
    rows.push_back({text::require_double(fields[0], source, line, "x"),
                    text::require_double(fields[1], source, line, "y")});
  }

  Points points(static_cast<Eigen::Index>(rows.size()), 2);
  for (std::size_t i = 0; i < rows.size(); ++i) points.row(static_cast<Eigen::Index>(i)) << rows[i][0], rows[i][1];
  return points;
}

Instance load_csv(const std::filesystem::path& path) {
  Instance instance;
  instance.name = path.stem().string();
  instance.waypoints = load_csv_points(path);
  validate(instance, path.string());
  return instance;
}

}  // namespace mrta
