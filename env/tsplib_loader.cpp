// TSPLIB 95 readers: .tsp instances with a NODE_COORD_SECTION, and .tour files.
#include <algorithm>
#include <cctype>
#include <climits>
#include <set>
#include <unordered_map>
#include <vector>

#include "env/loaders.hpp"
#include "env/text_parse.hpp"

namespace mrta {

namespace {

std::string upper(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return out;
}

// A header line "KEY : value", "KEY: value" or a bare "KEY"; the key upper-cased.
struct Entry {
  std::string key;
  std::string value;
};

Entry parse_entry(std::string_view line) {
  const auto colon = line.find(':');
  if (colon == std::string_view::npos) return {upper(text::trim(line)), {}};
  return {upper(text::trim(line.substr(0, colon))), std::string(text::trim(line.substr(colon + 1)))};
}

int parse_dimension(const std::string& value, const std::string& source, int line) {
  long long dimension = 0;
  if (text::parse_integer(value, dimension) != text::NumberStatus::ok || dimension > INT_MAX)
    text::fail(source, line, "DIMENSION '" + value + "' is not a positive integer");
  if (dimension < 1) text::fail(source, line, "DIMENSION must be at least 1, got " + value);
  return static_cast<int>(dimension);
}

EdgeWeightType parse_edge_weight_type(const std::string& value, const std::string& source, int line) {
  if (const auto type = edge_weight_type_named(upper(value))) return *type;
  text::fail(source, line, "EDGE_WEIGHT_TYPE '" + value + "' is not supported (known: EUC_2D, CEIL_2D, ATT, GEO)");
}

// A 1-based node id in 1..dimension, seen for the first time; returns it 0-based.
int parse_node_id(std::string_view field, int dimension, std::unordered_map<long long, int>& first_line,
                  const std::string& source, int line) {
  long long id = 0;
  if (text::parse_integer(field, id) != text::NumberStatus::ok)
    text::fail(source, line, "node id '" + std::string(field) + "' is not an integer");
  if (id < 1 || id > dimension)
    text::fail(source, line,
               "node id " + std::to_string(id) + " is out of range 1.." + std::to_string(dimension));
  const auto [seen, fresh] = first_line.emplace(id, line);
  if (!fresh)
    text::fail(source, line,
               "node id " + std::to_string(id) + " is repeated (first on line " + std::to_string(seen->second) + ")");
  return static_cast<int>(id - 1);
}

// Keywords that may appear in a coordinate file without changing what we read.
bool harmless(const Entry& entry) {
  if (entry.key == "COMMENT" || entry.key == "DISPLAY_DATA_TYPE") return true;  // display only
  if (entry.key == "NODE_COORD_TYPE") return upper(entry.value) == "TWOD_COORDS";
  if (entry.key == "EDGE_WEIGHT_FORMAT") return upper(entry.value) == "FUNCTION";  // distances from coordinates
  return false;
}

[[noreturn]] void reject_keyword(const Entry& entry, const std::string& source, int line) {
  if (entry.key.ends_with("_SECTION"))
    text::fail(source, line, entry.key + " is not supported (only NODE_COORD_SECTION and TOUR_SECTION)");
  if (entry.key == "NODE_COORD_TYPE" || entry.key == "EDGE_WEIGHT_FORMAT")
    text::fail(source, line, entry.key + " '" + entry.value + "' is not supported");
  text::fail(source, line, "unknown keyword '" + entry.key + "'");
}

// Walks the header "KEY : value" lines up to the line `section`, rejecting a
// repeated keyword (COMMENT may repeat) and handing every other entry to
// on_entry(entry, line). Returns the index of the first line after `section`.
template <class OnEntry>
int read_header(const std::vector<std::string_view>& lines, const std::string& source, const std::string& section,
                OnEntry on_entry) {
  std::set<std::string> given;
  int line = 0;  // 1-based number of lines[line - 1]
  for (;;) {
    if (line == static_cast<int>(lines.size())) text::fail(source, line, "end of file before " + section);
    const std::string_view row = text::trim(lines[line++]);
    if (row.empty()) continue;
    const Entry entry = parse_entry(row);
    if (entry.key == section) return line;
    if (entry.key != "COMMENT" && !given.insert(entry.key).second)
      text::fail(source, line, entry.key + " is given twice");
    on_entry(entry, line);
  }
}

}  // namespace

Instance load_tsplib(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::string content = text::read_file(path);
  const auto lines = text::split_lines(content);
  const int line_count = static_cast<int>(lines.size());

  Instance instance;
  int dimension = 0;  // 0 until DIMENSION is read
  bool has_edge_weight = false;
  int line = read_header(lines, source, "NODE_COORD_SECTION", [&](const Entry& entry, int at) {
    if (entry.key == "EOF") {
      text::fail(source, at, "EOF before NODE_COORD_SECTION");
    } else if (entry.key == "NAME") {
      instance.name = text::require_name(entry.value, source, at, "NAME");
    } else if (entry.key == "TYPE") {
      if (upper(entry.value) != "TSP") text::fail(source, at, "TYPE '" + entry.value + "' is not supported (only TSP)");
    } else if (entry.key == "DIMENSION") {
      dimension = parse_dimension(entry.value, source, at);
    } else if (entry.key == "EDGE_WEIGHT_TYPE") {
      instance.edge_weight = parse_edge_weight_type(entry.value, source, at);
      has_edge_weight = true;
    } else if (!harmless(entry)) {
      reject_keyword(entry, source, at);
    }
  });
  if (dimension == 0) text::fail(source, line, "NODE_COORD_SECTION before DIMENSION");
  // Without it `--distance tsplib` would have to guess how to round.
  if (!has_edge_weight) text::fail(source, line, "NODE_COORD_SECTION before EDGE_WEIGHT_TYPE");
  if (instance.name.empty()) instance.name = path.stem().string();

  // Rows are kept as read (memory bounded by the file, not by DIMENSION), placed by id at the end.
  struct Node {
    int index;
    double x, y;
  };
  std::vector<Node> nodes;
  std::unordered_map<long long, int> first_line;
  int end_line = line_count;  // where the section ends, for a short count
  while (line < line_count) {
    const std::string_view row = text::trim(lines[line++]);
    if (row.empty()) continue;
    if (upper(row) == "EOF") {
      end_line = line;
      break;  // anything after EOF is not part of the instance
    }
    if (static_cast<int>(nodes.size()) == dimension)
      text::fail(source, line, "more node lines than DIMENSION (" + std::to_string(dimension) + "); expected EOF");
    const auto fields = text::split_whitespace(row);
    if (fields.size() != 3)
      text::fail(source, line, "expected 3 fields, got " + std::to_string(fields.size()));
    const int index = parse_node_id(fields[0], dimension, first_line, source, line);
    const double x = text::require_coordinate(fields[1], source, line, "x coordinate");
    const double y = text::require_coordinate(fields[2], source, line, "y coordinate");
    nodes.push_back({index, x, y});
  }
  if (static_cast<int>(nodes.size()) < dimension)
    text::fail(source, end_line,
               "NODE_COORD_SECTION has " + std::to_string(nodes.size()) + " nodes, DIMENSION is " +
                   std::to_string(dimension));

  instance.waypoints.resize(dimension, 2);
  for (const Node& node : nodes) instance.waypoints.row(node.index) << node.x, node.y;
  validate(instance, source);
  return instance;
}

std::vector<int> load_tsplib_tour(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::string content = text::read_file(path);
  const auto lines = text::split_lines(content);
  const int line_count = static_cast<int>(lines.size());

  int dimension = 0;
  int line = read_header(lines, source, "TOUR_SECTION", [&](const Entry& entry, int at) {
    if (entry.key == "TYPE") {
      if (upper(entry.value) != "TOUR") text::fail(source, at, "TYPE '" + entry.value + "' is not TOUR");
    } else if (entry.key == "DIMENSION") {
      dimension = parse_dimension(entry.value, source, at);
    } else if (entry.key != "NAME" && entry.key != "COMMENT") {
      reject_keyword(entry, source, at);
    }
  });
  if (dimension == 0) text::fail(source, line, "TOUR_SECTION before DIMENSION");

  // Ids may sit one or many to a line; -1 (or EOF) ends the tour.
  std::vector<int> tour;
  std::unordered_map<long long, int> first_line;
  int end_line = line_count;
  bool ended = false;
  while (!ended && line < line_count) {
    const std::string_view row = text::trim(lines[line++]);
    if (upper(row) == "EOF") {
      end_line = line;
      break;
    }
    for (const std::string_view field : text::split_whitespace(row)) {
      if (ended) text::fail(source, line, std::string("'").append(field).append("' after the closing -1"));
      if (field == "-1") {
        ended = true;
        end_line = line;
        continue;
      }
      if (static_cast<int>(tour.size()) == dimension)
        text::fail(source, line, "more tour nodes than DIMENSION (" + std::to_string(dimension) + ")");
      tour.push_back(parse_node_id(field, dimension, first_line, source, line));
    }
  }
  if (static_cast<int>(tour.size()) < dimension)
    text::fail(source, end_line,
               "TOUR_SECTION has " + std::to_string(tour.size()) + " nodes, DIMENSION is " + std::to_string(dimension));
  return tour;
}

}  // namespace mrta
