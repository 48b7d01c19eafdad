// CSV instances: one "x,y" row per waypoint, an optional header row first
// naming the columns "x" and "y" in either order (so "y,x" reads correctly).
#include <algorithm>
#include <array>
#include <cctype>
#include <string>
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

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// The column of y in a header row: 1 for "x,y", 0 for "y,x" (names case-insensitive);
// any other header is an error quoting (a prefix of) it.
int y_column(std::string_view row, const std::vector<std::string_view>& fields, const std::string& source, int line) {
  if (fields.size() == 2) {
    const std::string first = lower(fields[0]), second = lower(fields[1]);
    if (first == "x" && second == "y") return 1;
    if (first == "y" && second == "x") return 0;
  }
  const std::string shown = row.size() > 40 ? std::string(row.substr(0, 37)) + "..." : std::string(row);
  text::fail(source, line, "header '" + shown + "' is not x,y (the columns are x and y, in either order)");
}
}  // namespace

Points load_csv_points(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::string content = text::read_file(path);
  const auto lines = text::split_lines(content);

  std::vector<std::array<double, 2>> rows;
  bool first = true;
  int y = 1;  // the column of y; x is the other one
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    const std::string_view row = text::trim(lines[i]);
    if (row.empty()) continue;
    const auto fields = text::split_on(row, ',');
    const bool header = first && is_header(fields);
    first = false;
    if (header) {
      y = y_column(row, fields, source, line);
      continue;
    }
    if (fields.size() != 2)
      text::fail(source, line, "expected 2 fields (" + std::string(y == 1 ? "x,y" : "y,x") + "), got " +
                                   std::to_string(fields.size()));
    rows.push_back({text::require_coordinate(fields[1 - y], source, line, "x"),
                    text::require_coordinate(fields[y], source, line, "y")});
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
