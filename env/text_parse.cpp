#include "env/text_parse.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <system_error>

#include "env/coordinates.hpp"
#include "env/error.hpp"

namespace mrta::text {

void fail(const std::string& source, int line, const std::string& problem) {
  throw Error(line > 0 ? source + " line " + std::to_string(line) + ": " + problem : source + ": " + problem);
}

std::string read_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  // C stdio rather than iostreams: errno says why an open or a read failed.
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(source.c_str(), "rb"), &std::fclose);
  if (!file) fail(source, 0, "cannot open (" + std::generic_category().message(errno) + ")");
  std::string text;
  char buffer[1 << 16];
  std::size_t got;
  while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, got);
  // A directory opens fine on Linux and fails here with EISDIR.
  if (std::ferror(file.get())) fail(source, 0, "cannot read (" + std::generic_category().message(errno) + ")");
  if (text.find_first_not_of(" \t\r\n\f\v") == std::string::npos)
    fail(source, 0, "the file is empty");
  return text;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (line.ends_with('\r')) line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

std::string_view trim(std::string_view s) {
  constexpr std::string_view blank = " \t\r";
  const auto first = s.find_first_not_of(blank);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(blank) - first + 1);
}

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> fields;
  constexpr std::string_view blank = " \t\r";
  for (auto start = line.find_first_not_of(blank); start != std::string_view::npos;
       start = line.find_first_not_of(blank, start)) {
    const auto end = std::min(line.find_first_of(blank, start), line.size());
    fields.push_back(line.substr(start, end - start));
    start = end;
  }
  return fields;
}

std::vector<std::string_view> split_on(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  for (;;) {
    const auto end = line.find(separator);
    fields.push_back(trim(line.substr(0, end)));
    if (end == std::string_view::npos) return fields;
    line.remove_prefix(end + 1);
  }
}

namespace {
// from_chars takes no '+'; accept one, but not "+-1" or "++1".
std::string_view without_plus(std::string_view field) {
  if (field.size() > 1 && field[0] == '+' && field[1] != '-' && field[1] != '+') field.remove_prefix(1);
  return field;
}

template <class T>
NumberStatus parse_whole(std::string_view field, T& value) {
  field = without_plus(field);
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec == std::errc::result_out_of_range && ptr == end) return NumberStatus::out_of_range;
  if (ec != std::errc{} || ptr != end || field.empty()) return NumberStatus::not_a_number;
  return NumberStatus::ok;
}
}  // namespace

NumberStatus parse_double(std::string_view field, double& value) {
  double parsed = 0.0;
  const NumberStatus status = parse_whole(field, parsed);
  // from_chars spells NaN and infinity as text; a coordinate must never be one.
  if (status == NumberStatus::ok && !std::isfinite(parsed)) return NumberStatus::not_finite;
  if (status == NumberStatus::ok) value = parsed;
  return status;
}

NumberStatus parse_integer(std::string_view field, long long& value) { return parse_whole(field, value); }

std::string excerpt(std::string_view field) {
  constexpr std::size_t most = 40;
  if (field.size() <= most) return std::string(field);
  std::size_t cut = most;
  while (cut > 0 && (static_cast<unsigned char>(field[cut]) & 0xC0) == 0x80) --cut;
  return std::string(field.substr(0, cut)) + "...";
}

int require_count(std::string_view field, const std::string& source, int line, const std::string& what, int most) {
  long long value = 0;
  const NumberStatus status = parse_integer(field, value);
  if (status == NumberStatus::ok && value >= 0 && value <= most) return static_cast<int>(value);
  fail(source, line, fmt::format("{} '{}' is not a whole number in 0..{}", what, excerpt(field), most));
}

double require_double(std::string_view field, const std::string& source, int line, const std::string& what) {
  double value = 0.0;
  const std::string quoted = what + " '" + excerpt(field) + "'";
  switch (parse_double(field, value)) {
    case NumberStatus::ok: return value;
    case NumberStatus::not_a_number: fail(source, line, quoted + " is not a number");
    case NumberStatus::not_finite: fail(source, line, quoted + " is not finite");
    case NumberStatus::out_of_range: fail(source, line, quoted + " is out of range");
  }
  fail(source, line, quoted + " is not a number");
}

const std::string& require_name(const std::string& name, const std::string& source, int line, const std::string& what) {
  if (name.size() > max_name_length)
    fail(source, line, what + " is " + std::to_string(name.size()) + " bytes long, more than " +
                           std::to_string(max_name_length));
  return name;
}

double require_coordinate(std::string_view field, const std::string& source, int line, const std::string& what) {
  const double value = require_double(field, source, line, what);
  check_coordinate(value, source, line, what);
  return value;
}

}  // namespace mrta::text
