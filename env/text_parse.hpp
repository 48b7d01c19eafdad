// Text helpers shared by the instance loaders (internal to env/): reading a
// whole file, splitting it into lines and fields, and strict number parsing.
// Every error is an mrta::Error worded "<source> line <n>: <problem>".
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mrta::text {

// Throws "<source> line <line>: <problem>", or "<source>: <problem>" when line is 0.
[[noreturn]] void fail(const std::string& source, int line, const std::string& problem);

// The whole file. Throws naming `path` when it is missing or unreadable, or
// when it is empty or holds only whitespace.
std::string read_file(const std::filesystem::path& path);

// Lines without their terminator ('\n' or "\r\n"); a leading UTF-8 BOM is
// dropped. Line i of the result is line i + 1 of the file. Views into `text`.
std::vector<std::string_view> split_lines(std::string_view text);

std::string_view trim(std::string_view s);                           // spaces, tabs, '\r'
std::vector<std::string_view> split_whitespace(std::string_view line);  // runs of spaces/tabs
std::vector<std::string_view> split_on(std::string_view line, char separator);  // each field trimmed

enum class NumberStatus {
  ok,
  not_a_number,  // the whole field is not a decimal number ("abc", "1.5x", "", "0x10")
  not_finite,    // spelt "nan", "inf" or "infinity": rejected, never parsed
  out_of_range,  // overflows a double (or the integer type)
};

// The whole field, strictly (std::from_chars; an optional leading '+').
NumberStatus parse_double(std::string_view field, double& value);
NumberStatus parse_integer(std::string_view field, long long& value);

// A field as messages quote it: at most 40 bytes, cut at a UTF-8 character
// boundary and ending in "..." when longer, so no message repeats a whole line.
std::string excerpt(std::string_view field);

// parse_double that throws "<source> line <line>: <what> '<field>' is not a number"
// (or "is not finite", "is out of range"), quoting excerpt(field).
double require_double(std::string_view field, const std::string& source, int line, const std::string& what);

// A whole number in 0..most (a step, a count of robots or waypoints), for
// values a program stores in an int; anything else throws like require_double.
int require_count(std::string_view field, const std::string& source, int line, const std::string& what, int most);

// A name read from a file (an instance's or a scenario's): at most max_name_length
// bytes, since messages and plans repeat it. Longer: "<source> line <line>: <what> is ...".
inline constexpr std::size_t max_name_length = 200;
const std::string& require_name(const std::string& name, const std::string& source, int line, const std::string& what);

// require_double, then check_coordinate (env/coordinates.hpp): finite and within ±1e150.
double require_coordinate(std::string_view field, const std::string& source, int line, const std::string& what);

}  // namespace mrta::text
