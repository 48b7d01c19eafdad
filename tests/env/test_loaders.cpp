// Loaders: TSPLIB, JSON, CSV, starts, and the atomic JSON writer. Every
// malformed input must name the file, the line where there is one, and the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

#include "env/distance.hpp"
#include "env/error.hpp"
#include "env/loaders.hpp"
#include "env/rng.hpp"
#include "test_support.hpp"

namespace mrta {
namespace {

namespace fs = std::filesystem;

fs::path write_file(const fs::path& dir, const std::string& name, const std::string& content) {
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// Runs `load`, expecting an mrta::Error whose message contains every one of `parts`.
void expect_error(const std::function<void()>& load, std::initializer_list<std::string> parts) {
  try {
    load();
  } catch (const Error& e) {
    const std::string message = e.what();
    for (const std::string& part : parts)
      EXPECT_NE(message.find(part), std::string::npos) << "message: " << message << "\nmissing: " << part;
    return;
  }
  ADD_FAILURE() << "no mrta::Error thrown";
}

// ---------------------------------------------------------------- TSPLIB

// A TSPLIB file: the five header lines, NODE_COORD_SECTION on line 6, nodes from line 7.
std::string tsp(const std::string& nodes, const std::string& edge_weight = "EUC_2D", const std::string& dimension = "3") {
  return "NAME : tiny\nTYPE : TSP\nCOMMENT : three: nodes\nDIMENSION : " + dimension +
         "\nEDGE_WEIGHT_TYPE : " + edge_weight + "\nNODE_COORD_SECTION\n" + nodes;
}
const std::string three_nodes = "1 0 0\n2 3 4\n3 6.5 -1e2\n";

class TsplibLoader : public testing::Test {
 protected:
  fs::path dir = test::scratch_dir("tsplib");
  fs::path file(const std::string& content, const std::string& name = "kroA100.tsp") {
    return write_file(dir, name, content);
  }
  void expect_bad(const std::string& content, std::initializer_list<std::string> parts) {
    const fs::path path = file(content);
    expect_error([&] { load_tsplib(path); }, parts);
  }
};

TEST_F(TsplibLoader, ReadsHeaderAndCoordinates) {
  const Instance instance = load_tsplib(file(tsp(three_nodes + "EOF\n")));
  EXPECT_EQ(instance.name, "tiny");
  ASSERT_EQ(instance.size(), 3);
  EXPECT_EQ(instance.waypoints(1, 0), 3.0);
  EXPECT_EQ(instance.waypoints(1, 1), 4.0);
  EXPECT_EQ(instance.waypoints(2, 0), 6.5);
  EXPECT_EQ(instance.waypoints(2, 1), -100.0);
  EXPECT_EQ(instance.starts.rows(), 0);
  EXPECT_EQ(instance.edge_weight, EdgeWeightType::euc_2d);
}

TEST_F(TsplibLoader, ANameLongerThan200BytesIsAnErrorWithItsLine) {
  std::string text = tsp(three_nodes);
  text.replace(0, std::string("NAME : tiny").size(), "NAME : " + std::string(300, 'x'));
  expect_bad(text, {"kroA100.tsp line 1: NAME is 300 bytes long, more than 200"});
}

TEST_F(TsplibLoader, AcceptsAnySpacingAroundTheColonAndNoEof) {
  const Instance instance = load_tsplib(
      file("NAME:a\nTYPE: TSP\nDIMENSION :2\n  EDGE_WEIGHT_TYPE  :  CEIL_2D  \nNODE_COORD_SECTION\n1 1 2\n\t2\t3   4"));
  EXPECT_EQ(instance.name, "a");
  EXPECT_EQ(instance.size(), 2);
  EXPECT_EQ(instance.waypoints(1, 1), 4.0);
  EXPECT_EQ(instance.edge_weight, EdgeWeightType::ceil_2d);
}

TEST_F(TsplibLoader, AcceptsCrlfLineEndings) {
  const Instance instance = load_tsplib(file("NAME : w\r\nTYPE : TSP\r\nDIMENSION : 1\r\nEDGE_WEIGHT_TYPE : ATT\r\n"
                                             "NODE_COORD_SECTION\r\n1 5 6\r\nEOF\r\n"));
  EXPECT_EQ(instance.name, "w");
  EXPECT_EQ(instance.waypoints(0, 1), 6.0);
  EXPECT_EQ(instance.edge_weight, EdgeWeightType::att);
}

TEST_F(TsplibLoader, NameDefaultsToTheFileStem) {
  const Instance instance =
      load_tsplib(file("TYPE : TSP\nDIMENSION : 1\nEDGE_WEIGHT_TYPE : GEO\nNODE_COORD_SECTION\n1 16.47 96.10\n", "burma1.tsp"));
  EXPECT_EQ(instance.name, "burma1");
  EXPECT_EQ(instance.edge_weight, EdgeWeightType::geo);
}

TEST_F(TsplibLoader, PlacesNodesByIdWhateverTheirOrder) {
  const Instance instance = load_tsplib(file(tsp("3 30 31\n1 10 11\n2 20 21\n")));
  EXPECT_EQ(instance.waypoints(0, 0), 10.0);
  EXPECT_EQ(instance.waypoints(2, 1), 31.0);
}

TEST_F(TsplibLoader, RejectsUnsupportedEdgeWeightTypes) {
  for (const std::string type : {"EXPLICIT", "EUC_3D", "MAN_2D"})
    expect_bad(tsp(three_nodes, type), {"kroA100.tsp line 5", "EDGE_WEIGHT_TYPE '" + type + "' is not supported"});
}

TEST_F(TsplibLoader, RejectsMissingEdgeWeightType) {
  expect_bad("TYPE : TSP\nDIMENSION : 3\nNODE_COORD_SECTION\n" + three_nodes,
             {"kroA100.tsp line 3", "NODE_COORD_SECTION before EDGE_WEIGHT_TYPE"});
}

TEST_F(TsplibLoader, RejectsTypesOtherThanTsp) {
  expect_bad("NAME : x\nTYPE : ATSP\n", {"kroA100.tsp line 2", "TYPE 'ATSP' is not supported"});
  expect_bad("TYPE: CVRP\n", {"kroA100.tsp line 1", "TYPE 'CVRP' is not supported"});
}

TEST_F(TsplibLoader, RejectsMissingNodeCoordSection) {
  expect_bad("NAME : x\nTYPE : TSP\nDIMENSION : 3\nEDGE_WEIGHT_TYPE : EUC_2D\n",
             {"kroA100.tsp line 4", "end of file before NODE_COORD_SECTION"});
  expect_bad("NAME : x\nDIMENSION : 3\nEOF\n", {"kroA100.tsp line 3", "EOF before NODE_COORD_SECTION"});
}

TEST_F(TsplibLoader, RejectsOtherSections) {
  expect_bad("TYPE : TSP\nDIMENSION : 3\nEDGE_WEIGHT_SECTION\n1 2 3\n",
             {"kroA100.tsp line 3", "EDGE_WEIGHT_SECTION is not supported"});
}

TEST_F(TsplibLoader, RejectsMissingDimension) {
  expect_bad("TYPE : TSP\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n" + three_nodes,
             {"kroA100.tsp line 3", "NODE_COORD_SECTION before DIMENSION"});
}

TEST_F(TsplibLoader, RejectsInvalidDimension) {
  for (const std::string dimension : {"abc", "1.5", "", "99999999999"})
    expect_bad(tsp(three_nodes, "EUC_2D", dimension), {"kroA100.tsp line 4", "DIMENSION '" + dimension + "'"});
}

TEST_F(TsplibLoader, RejectsZeroDimension) {
  expect_bad(tsp("", "EUC_2D", "0"), {"kroA100.tsp line 4", "DIMENSION must be at least 1, got 0"});
  expect_bad(tsp("", "EUC_2D", "-3"), {"kroA100.tsp line 4", "DIMENSION must be at least 1, got -3"});
}

TEST_F(TsplibLoader, RejectsTooFewNodeRows) {
  expect_bad(tsp("1 0 0\n2 3 4\nEOF\n"), {"kroA100.tsp line 9", "NODE_COORD_SECTION has 2 nodes, DIMENSION is 3"});
  expect_bad(tsp("1 0 0\n"), {"kroA100.tsp line 7", "has 1 nodes, DIMENSION is 3"});
}

TEST_F(TsplibLoader, RejectsExtraNodeRowsBeforeEof) {
  expect_bad(tsp(three_nodes + "4 1 1\nEOF\n"), {"kroA100.tsp line 10", "more node lines than DIMENSION (3)"});
}

TEST_F(TsplibLoader, IgnoresTextAfterEof) {
  EXPECT_EQ(load_tsplib(file(tsp(three_nodes + "EOF\nnot part of the instance\n"))).size(), 3);
}

TEST_F(TsplibLoader, RejectsNodeLinesWithTheWrongFieldCount) {
  expect_bad(tsp("1 0\n2 3 4\n3 5 6\n"), {"kroA100.tsp line 7: expected 3 fields, got 2"});
  expect_bad(tsp("1 0 0\n2 3 4 5\n3 5 6\n"), {"kroA100.tsp line 8: expected 3 fields, got 4"});
}

TEST_F(TsplibLoader, RejectsNonNumericFields) {
  expect_bad(tsp("1 0 0\n2 3 four\n3 5 6\n"), {"kroA100.tsp line 8", "y coordinate 'four' is not a number"});
  expect_bad(tsp("1 0 0\n2 3,5 4\n3 5 6\n"), {"kroA100.tsp line 8", "x coordinate '3,5' is not a number"});
  expect_bad(tsp("1 0 0\n2 0x10 4\n3 5 6\n"), {"kroA100.tsp line 8", "x coordinate '0x10' is not a number"});
}

TEST_F(TsplibLoader, RejectsNonFiniteCoordinates) {
  for (const std::string value : {"nan", "NaN", "inf", "-inf", "infinity"})
    expect_bad(tsp("1 0 0\n2 3 " + value + "\n3 5 6\n"),
               {"kroA100.tsp line 8", "y coordinate '" + value + "' is not finite"});
  expect_bad(tsp("1 1e999 0\n2 3 4\n3 5 6\n"), {"kroA100.tsp line 7", "x coordinate '1e999' is out of range"});
}

TEST_F(TsplibLoader, RejectsNodeIdsOutOfRange) {
  expect_bad(tsp("0 0 0\n2 3 4\n3 5 6\n"), {"kroA100.tsp line 7", "node id 0 is out of range 1..3"});
  expect_bad(tsp("1 0 0\n4 3 4\n3 5 6\n"), {"kroA100.tsp line 8", "node id 4 is out of range 1..3"});
  expect_bad(tsp("1 0 0\n2.0 3 4\n3 5 6\n"), {"kroA100.tsp line 8", "node id '2.0' is not an integer"});
}

TEST_F(TsplibLoader, RejectsRepeatedNodeIds) {
  expect_bad(tsp("1 0 0\n2 3 4\n1 5 6\n"), {"kroA100.tsp line 9", "node id 1 is repeated (first on line 7)"});
}

TEST_F(TsplibLoader, RejectsRepeatedAndUnknownKeywords) {
  expect_bad("NAME : a\nDIMENSION : 3\nDIMENSION : 4\n", {"kroA100.tsp line 3", "DIMENSION is given twice"});
  expect_bad("NAME : a\nCAPACITY : 3\n", {"kroA100.tsp line 2", "unknown keyword 'CAPACITY'"});
}

TEST_F(TsplibLoader, RejectsAnEmptyFile) {
  expect_bad("", {"kroA100.tsp", "the file is empty"});
  expect_bad("  \n\n\t\n", {"kroA100.tsp", "the file is empty"});
}

TEST_F(TsplibLoader, RejectsAMissingFileNamingThePath) {
  const fs::path path = dir / "absent.tsp";
  expect_error([&] { load_tsplib(path); }, {path.string(), "cannot open"});
}

// The shipped TSPLIB files: size, name and the first and last nodes.
struct RealFile {
  const char* file;
  int n;
  double first_x, first_y, last_x, last_y;
};
// Names the case in test logs instead of gtest's byte dump.
void PrintTo(const RealFile& file, std::ostream* os) { *os << file.file; }

class TsplibRealFiles : public testing::TestWithParam<RealFile> {};

TEST_P(TsplibRealFiles, Load) {
  const RealFile& expected = GetParam();
  MRTA_REQUIRE_TSPLIB(path, expected.file);
  const Instance instance = load_instance(path);
  EXPECT_EQ(instance.name, path.stem().string());
  ASSERT_EQ(instance.size(), expected.n);
  EXPECT_EQ(instance.edge_weight, EdgeWeightType::euc_2d);
  EXPECT_EQ(instance.waypoints(0, 0), expected.first_x);
  EXPECT_EQ(instance.waypoints(0, 1), expected.first_y);
  EXPECT_EQ(instance.waypoints(expected.n - 1, 0), expected.last_x);
  EXPECT_EQ(instance.waypoints(expected.n - 1, 1), expected.last_y);
}

INSTANTIATE_TEST_SUITE_P(TsplibData, TsplibRealFiles,
                         testing::Values(RealFile{"kroA100.tsp", 100, 1380, 939, 3950, 1558},
                                         RealFile{"kroA150.tsp", 150, 1380, 939, 2445, 1820},
                                         RealFile{"kroB150.tsp", 150, 1357, 1905, 48, 267},
                                         RealFile{"kroA200.tsp", 200, 1357, 1905, 3950, 1558},
                                         RealFile{"berlin52.tsp", 52, 565, 575, 1740, 245},
                                         RealFile{"eil51.tsp", 51, 37, 52, 30, 40}),
                         [](const auto& info) { return fs::path(info.param.file).stem().string(); });

// ---------------------------------------------------------------- TSPLIB tours

struct OptimalTour {
  const char* instance;
  const char* tour;
  double length;  // published optimum under the TSPLIB EUC_2D distance
};
void PrintTo(const OptimalTour& tour, std::ostream* os) { *os << tour.tour; }

class TsplibTour : public testing::TestWithParam<OptimalTour> {};

// Loader and TSPLIB distances together: the optimal tour has the published length.
TEST_P(TsplibTour, OptimalTourHasThePublishedLength) {
  const OptimalTour& expected = GetParam();
  MRTA_REQUIRE_TSPLIB(instance_path, expected.instance);
  MRTA_REQUIRE_TSPLIB(tour_path, expected.tour);
  const Instance instance = load_tsplib(instance_path);
  const std::vector<int> tour = load_tsplib_tour(tour_path);
  ASSERT_EQ(static_cast<int>(tour.size()), instance.size());
  const DistanceMatrix d(instance.waypoints, Metric::tsplib, instance.edge_weight);
  double length = 0.0;
  for (std::size_t i = 0; i < tour.size(); ++i) length += d(tour[i], tour[(i + 1) % tour.size()]);
  EXPECT_EQ(length, expected.length);
}

INSTANTIATE_TEST_SUITE_P(TsplibData, TsplibTour,
                         testing::Values(OptimalTour{"kroA100.tsp", "kroA100.opt.tour", 21282},
                                         OptimalTour{"berlin52.tsp", "berlin52.opt.tour", 7542},
                                         OptimalTour{"eil51.tsp", "eil51.opt.tour", 426}),
                         [](const auto& info) { return fs::path(info.param.instance).stem().string(); });

class TsplibTourReader : public TsplibLoader {};

TEST_F(TsplibTourReader, ReadsManyIdsPerLineZeroBased) {
  const fs::path path = file("NAME : t\nTYPE : TOUR\nDIMENSION : 4\nTOUR_SECTION\n1 3\n4\n2 -1\nEOF\n", "t.tour");
  EXPECT_EQ(load_tsplib_tour(path), (std::vector<int>{0, 2, 3, 1}));
}

TEST_F(TsplibTourReader, RejectsMalformedTours) {
  const std::string head = "NAME : t\nTYPE : TOUR\nDIMENSION : 3\nTOUR_SECTION\n";
  auto expect_bad_tour = [&](const std::string& content, std::initializer_list<std::string> parts) {
    const fs::path path = file(content, "t.tour");
    expect_error([&] { load_tsplib_tour(path); }, parts);
  };
  expect_bad_tour("TYPE : TSP\n", {"t.tour line 1", "TYPE 'TSP' is not TOUR"});
  expect_bad_tour(head + "1\n2\n2\n-1\n", {"t.tour line 7", "node id 2 is repeated (first on line 6)"});
  expect_bad_tour(head + "1\n5\n3\n-1\n", {"t.tour line 6", "node id 5 is out of range 1..3"});
  expect_bad_tour(head + "1\n2\n-1\n", {"t.tour line 7", "TOUR_SECTION has 2 nodes, DIMENSION is 3"});
  expect_bad_tour(head + "1 2 3 -1 4\n", {"t.tour line 5", "'4' after the closing -1"});
  expect_bad_tour("NAME : t\nTOUR_SECTION\n1\n", {"t.tour line 2", "TOUR_SECTION before DIMENSION"});
}

// ---------------------------------------------------------------- JSON

class JsonLoader : public testing::Test {
 protected:
  fs::path dir = test::scratch_dir("json");
  fs::path file(const std::string& content, const std::string& name = "inst.json") {
    return write_file(dir, name, content);
  }
  void expect_bad(const std::string& content, std::initializer_list<std::string> parts) {
    const fs::path path = file(content);
    expect_error([&] { load_json(path); }, parts);
  }
};

TEST_F(JsonLoader, ReadsNameWaypointsAndStarts) {
  const Instance instance =
      load_json(file(R"({"name": "depot-run", "waypoints": [[0.5, 1], [-2, 3.25]], "starts": [[9, 8]]})"));
  EXPECT_EQ(instance.name, "depot-run");
  ASSERT_EQ(instance.size(), 2);
  EXPECT_EQ(instance.waypoints(0, 1), 1.0);
  EXPECT_EQ(instance.waypoints(1, 0), -2.0);
  EXPECT_EQ(instance.waypoints(1, 1), 3.25);
  ASSERT_EQ(instance.starts.rows(), 1);
  EXPECT_EQ(instance.starts(0, 0), 9.0);
}

TEST_F(JsonLoader, StartsAndNameAreOptional) {
  const Instance instance = load_json(file(R"({"waypoints": [[1, 2]]})", "field.json"));
  EXPECT_EQ(instance.name, "field");
  EXPECT_EQ(instance.starts.rows(), 0);
}

TEST_F(JsonLoader, RejectsInvalidJsonWithItsPosition) {
  expect_bad("{\"waypoints\": [[1, 2],\n  [3, 4],,]}", {"inst.json", "invalid JSON", "line 2, column 10"});
  expect_bad("{\"waypoints\": [[1, 2]]", {"inst.json", "invalid JSON", "line 1"});
}

TEST_F(JsonLoader, RejectsMissingWaypoints) {
  expect_bad(R"({"name": "x"})", {"inst.json", "missing \"waypoints\""});
}

TEST_F(JsonLoader, RejectsAWaypointThatIsNotTwoNumbers) {
  expect_bad(R"({"waypoints": [[1, 2], [3]]})", {"inst.json", "waypoints[1] is not an array of 2 numbers"});
  expect_bad(R"({"waypoints": [[1, 2], [3, 4], [5, 6, 7]]})", {"inst.json", "waypoints[2] is not an array of 2 numbers"});
  expect_bad(R"({"waypoints": [[1, "2"]]})", {"inst.json", "waypoints[0] is not an array of 2 numbers"});
  expect_bad(R"({"waypoints": [5]})", {"inst.json", "waypoints[0] is not an array of 2 numbers"});
  expect_bad(R"({"waypoints": [[1, 2]], "starts": [[true, 1]]})", {"inst.json", "starts[0] is not an array of 2 numbers"});
  expect_bad(R"({"waypoints": {"a": 1}})", {"inst.json", "\"waypoints\" must be an array"});
}

TEST_F(JsonLoader, RejectsNonFiniteValues) {
  // JSON has no NaN or infinity: such values can only be overflows or bare words.
  expect_bad(R"({"waypoints": [[1e400, 2]]})", {"inst.json", "invalid JSON", "1e400"});
  expect_bad(R"({"waypoints": [[NaN, 2]]})", {"inst.json", "invalid JSON"});
  expect_bad(R"({"waypoints": [[Infinity, 2]]})", {"inst.json", "invalid JSON"});
}

TEST_F(JsonLoader, RejectsEmptyWaypoints) {
  expect_bad(R"({"waypoints": []})", {"inst.json", "no waypoints"});
}

TEST_F(JsonLoader, RejectsOtherShapes) {
  expect_bad("[[1, 2]]", {"inst.json", "expected an object"});
  expect_bad(R"({"name": 3, "waypoints": [[1, 2]]})", {"inst.json", "\"name\" must be a string"});
  expect_bad(R"({"waypoints": [[1, 2]], "strats": [[0, 0]]})", {"inst.json", "unknown key \"strats\""});
}

TEST_F(JsonLoader, KeepsTheTsplibEdgeWeightType) {
  const Instance geo = load_json(file(R"({"waypoints": [[1, 2], [3, 4]], "edge_weight_type": "GEO"})"));
  EXPECT_EQ(geo.edge_weight, EdgeWeightType::geo);
  EXPECT_EQ(load_json(file(R"({"waypoints": [[1, 2]]})")).edge_weight, EdgeWeightType::euc_2d);
  expect_bad(R"({"waypoints": [[1, 2]], "edge_weight_type": "geo"})",
             {"inst.json", "\"edge_weight_type\" is \"geo\" (known: EUC_2D, CEIL_2D, ATT, GEO)"});
  expect_bad(R"({"waypoints": [[1, 2]], "edge_weight_type": [1]})", {"\"edge_weight_type\" is an array of 1"});
}

TEST_F(JsonLoader, NamesAreAtMost200Bytes) {
  EXPECT_EQ(load_json(file(R"({"name": ")" + std::string(200, 'n') + R"(", "waypoints": [[1, 2]]})")).name.size(), 200u);
  expect_bad(R"({"name": ")" + std::string(201, 'n') + R"(", "waypoints": [[1, 2]]})",
             {"inst.json: \"name\" is 201 bytes long, more than 200"});
}

TEST_F(JsonLoader, QuotesAtMostAShortPrefixOfABadValue) {
  const std::string long_key(5000, 'k');
  expect_bad(R"({"waypoints": [[1, 2]], ")" + long_key + R"(": 1})", {"unknown key \"" + std::string(36, 'k') + "..."});
  expect_bad(R"({"waypoints": [[1, 2], [[[[[1]]]]]]})", {"waypoints[1] is not an array of 2 numbers: an array of 1"});
  expect_bad(R"({"waypoints": )" + std::string(100, '[') + std::string(100, ']') + "}", {"inst.json", "nested deeper than 64"});
}

TEST_F(JsonLoader, RejectsAnEmptyFile) {
  expect_bad("", {"inst.json", "the file is empty"});
}

// ---------------------------------------------------------------- JSON save

class JsonSave : public JsonLoader {};

TEST_F(JsonSave, RoundTripsEveryDoubleExactly) {
  Pcg64 rng(7);
  Instance instance;
  instance.name = "round \"trip\"";
  instance.waypoints.resize(200, 2);
  for (int i = 0; i < 200; ++i)
    for (int c = 0; c < 2; ++c) instance.waypoints(i, c) = (rng.uniform() - 0.5) * std::pow(10.0, (i % 41) - 20);
  instance.waypoints.row(0) << 0.1, 1.0 / 3.0;
  instance.waypoints.row(1) << -0.0, 4.9e-324;
  instance.waypoints.row(2) << 1e150, -2.2250738585072014e-308;  // the largest accepted magnitude
  instance.starts.resize(2, 2);
  instance.starts << 0.25, -7.125, 1e-300, 123456789.123456789;

  const fs::path path = dir / "saved.json";
  save_json(instance, path);
  const Instance loaded = load_json(path);
  EXPECT_EQ(loaded.name, instance.name);
  ASSERT_EQ(loaded.size(), instance.size());
  for (int i = 0; i < instance.size(); ++i)
    for (int c = 0; c < 2; ++c) EXPECT_EQ(loaded.waypoints(i, c), instance.waypoints(i, c)) << "row " << i;
  EXPECT_TRUE(std::signbit(loaded.waypoints(1, 0)));
  ASSERT_EQ(loaded.starts.rows(), 2);
  EXPECT_EQ(loaded.starts, instance.starts);
}

TEST_F(JsonSave, AGeoInstanceReadsBackAsGeo) {
  Instance instance;
  instance.name = "ulysses";
  instance.waypoints.resize(2, 2);
  instance.waypoints << 38.24, 20.42, 39.57, 26.15;
  for (const EdgeWeightType type : {EdgeWeightType::geo, EdgeWeightType::att, EdgeWeightType::ceil_2d}) {
    instance.edge_weight = type;
    save_json(instance, dir / "typed.json");
    EXPECT_EQ(load_json(dir / "typed.json").edge_weight, type) << to_string(type);
  }
}

TEST_F(JsonSave, WritesStartsOnlyWhenPresent) {
  Instance instance;
  instance.name = "plain";
  instance.waypoints.resize(1, 2);
  instance.waypoints << 1, 2;
  const fs::path path = dir / "plain.json";
  save_json(instance, path);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("starts"), std::string::npos) << text;
  EXPECT_EQ(text.find("edge_weight_type"), std::string::npos) << text;  // EUC_2D, the default, is not written
  EXPECT_EQ(load_json(path).starts.rows(), 0);
}

TEST_F(JsonSave, ReplacesAnExistingFileAndLeavesNoTemporary) {
  const fs::path path = file(R"({"waypoints": [[0, 0]]})", "out.json");
  Instance instance;
  instance.name = "new";
  instance.waypoints.resize(2, 2);
  instance.waypoints << 1, 2, 3, 4;
  save_json(instance, path);
  EXPECT_EQ(load_json(path).size(), 2);
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
}

TEST_F(JsonSave, AFailedSaveLeavesTheOldFileUntouched) {
  const std::string old_content = R"({"waypoints": [[0, 0]]})";
  const fs::path path = file(old_content, "keep.json");
  Instance bad;
  bad.name = "bad";
  bad.waypoints.resize(1, 2);
  bad.waypoints << std::nan(""), 1;
  expect_error([&] { save_json(bad, path); }, {"keep.json", "waypoint 0 x is NaN"});
  std::ifstream in(path);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), old_content);
}

TEST_F(JsonSave, RejectsAMissingFolderNamingThePath) {
  Instance instance;
  instance.waypoints.resize(1, 2);
  instance.waypoints << 1, 2;
  const fs::path path = dir / "no-such-folder" / "out.json";
  expect_error([&] { save_json(instance, path); }, {path.string()});
  EXPECT_FALSE(fs::exists(path.parent_path()));
}

// ---------------------------------------------------------------- CSV

class CsvLoader : public testing::Test {
 protected:
  fs::path dir = test::scratch_dir("csv");
  fs::path file(const std::string& content, const std::string& name = "points.csv") {
    return write_file(dir, name, content);
  }
  void expect_bad(const std::string& content, std::initializer_list<std::string> parts) {
    const fs::path path = file(content);
    expect_error([&] { load_csv(path); }, parts);
  }
};

TEST_F(CsvLoader, ReadsRowsAfterAHeader) {
  const Instance instance = load_csv(file("x,y\n1,2\n3.5, -4e1\n", "field-a.csv"));
  EXPECT_EQ(instance.name, "field-a");
  ASSERT_EQ(instance.size(), 2);
  EXPECT_EQ(instance.waypoints(1, 0), 3.5);
  EXPECT_EQ(instance.waypoints(1, 1), -40.0);
}

TEST_F(CsvLoader, ReadsRowsWithoutAHeaderSkippingBlankLines) {
  const Instance instance = load_csv(file("\n1,2\r\n\n  +3 ,\t4  \n\n"));
  ASSERT_EQ(instance.size(), 2);
  EXPECT_EQ(instance.waypoints(0, 0), 1.0);
  EXPECT_EQ(instance.waypoints(1, 0), 3.0);
  EXPECT_EQ(instance.waypoints(1, 1), 4.0);
}

TEST_F(CsvLoader, RejectsWrongFieldCountsWithTheLine) {
  expect_bad("x,y\n1,2\n\n3\n", {"points.csv line 4", "expected 2 fields (x,y), got 1"});
  expect_bad("1,2\n3,4,5\n", {"points.csv line 2", "expected 2 fields (x,y), got 3"});
  expect_bad("1,2,\n", {"points.csv line 1", "got 3"});
  expect_bad("x,y,z\n1,2\n", {"points.csv line 1", "header 'x,y,z' is not x,y"});
}

TEST_F(CsvLoader, MapsTheHeadersColumnsByName) {
  const Instance swapped = load_csv(file("y,x\n1,2\n3,4\n"));
  ASSERT_EQ(swapped.size(), 2);
  EXPECT_EQ(swapped.waypoints(0, 0), 2.0);
  EXPECT_EQ(swapped.waypoints(0, 1), 1.0);
  EXPECT_EQ(swapped.waypoints(1, 0), 4.0);
  const Instance upper = load_csv(file(" X , Y \n5,6\n"));
  EXPECT_EQ(upper.waypoints(0, 0), 5.0);
  EXPECT_EQ(upper.waypoints(0, 1), 6.0);
  // Starts files share the reader.
  const Points starts = load_starts(file("y,x\n7,8\n", "s.csv"));
  EXPECT_EQ(starts(0, 0), 8.0);
}

TEST_F(CsvLoader, RefusesAnyOtherHeaderQuotingIt) {
  expect_bad("x,yy\n1,2\n", {"points.csv line 1: header 'x,yy' is not x,y (the columns are x and y, in either order)"});
  expect_bad("lat,lon\n1,2\n", {"points.csv line 1", "header 'lat,lon'"});
  expect_bad("x,x\n1,2\n", {"header 'x,x'"});
  expect_bad(std::string(500, 'a') + ",b\n1,2\n", {"header '" + std::string(37, 'a') + "...' is not x,y"});
  // Data rows after a "y,x" header name the columns in that order.
  expect_bad("y,x\n1,2,3\n", {"points.csv line 2", "expected 2 fields (y,x), got 3"});
}

TEST_F(CsvLoader, RejectsNonNumericValuesWithTheLine) {
  expect_bad("x,y\n1,2\n3,abc\n", {"points.csv line 3", "y 'abc' is not a number"});
  expect_bad("1,2\n1.5x,2\n", {"points.csv line 2", "x '1.5x' is not a number"});
  expect_bad("1,2\n,2\n", {"points.csv line 2", "x '' is not a number"});
  expect_bad("1,abc\n", {"points.csv line 1", "y 'abc' is not a number"});  // half numeric: data, not a header
}

TEST_F(CsvLoader, RejectsNanAndInfText) {
  for (const std::string value : {"nan", "NaN", "inf", "-inf", "Infinity"})
    expect_bad("x,y\n1,2\n" + value + ",2\n", {"points.csv line 3", "x '" + value + "' is not finite"});
  expect_bad("nan,nan\n1,2\n", {"points.csv line 1", "x 'nan' is not finite"});  // not taken for a header
  expect_bad("1,1e999\n", {"points.csv line 1", "y '1e999' is out of range"});
}

TEST_F(CsvLoader, RejectsAHeaderWithoutRows) {
  expect_bad("x,y\n\n", {"points.csv", "no waypoints"});
}

TEST_F(CsvLoader, RejectsAnEmptyFile) {
  expect_bad("", {"points.csv", "the file is empty"});
  expect_bad("\n\r\n", {"points.csv", "the file is empty"});
}

// ---------------------------------------------------------------- dispatch

class LoadInstance : public CsvLoader {};

TEST_F(LoadInstance, PicksTheFormatByExtension) {
  EXPECT_EQ(load_instance(file("1,2\n3,4\n5,6\n", "a.CSV")).size(), 3);
  EXPECT_EQ(load_instance(file(R"({"waypoints": [[1, 2]]})", "b.json")).size(), 1);
  EXPECT_EQ(load_instance(file(tsp(three_nodes), "c.tsp")).size(), 3);
}

TEST_F(LoadInstance, RejectsUnknownExtensions) {
  const fs::path txt = file("1,2\n", "points.txt");
  expect_error([&] { load_instance(txt); }, {txt.string(), "unknown file extension '.txt'", ".tsp, .json, .csv"});
  const fs::path bare = file("1,2\n", "points");
  expect_error([&] { load_instance(bare); }, {bare.string(), "no file extension"});
}

TEST_F(LoadInstance, RejectsMissingOrUnreadableFilesNamingThePath) {
  for (const std::string name : {"absent.tsp", "absent.json", "absent.csv"}) {
    const fs::path path = dir / name;
    expect_error([&] { load_instance(path); }, {path.string(), "cannot open", "No such file"});
  }
  const fs::path folder = dir / "folder.csv";
  fs::create_directory(folder);
  expect_error([&] { load_instance(folder); }, {folder.string(), "cannot read"});
}

// ---------------------------------------------------------------- starts

class LoadStarts : public CsvLoader {};

TEST_F(LoadStarts, ReadsJsonListsObjectsAndCsv) {
  const Points list = load_starts(file("[[1, 2], [3, 4]]", "s.json"));
  ASSERT_EQ(list.rows(), 2);
  EXPECT_EQ(list(1, 0), 3.0);
  const Points object = load_starts(file(R"({"name": "x", "waypoints": [[0, 0]], "starts": [[5, 6]]})", "o.json"));
  ASSERT_EQ(object.rows(), 1);
  EXPECT_EQ(object(0, 1), 6.0);
  const Points csv = load_starts(file("x,y\n7,8\n", "s.csv"));
  ASSERT_EQ(csv.rows(), 1);
  EXPECT_EQ(csv(0, 0), 7.0);
}

TEST_F(LoadStarts, RejectsMalformedStarts) {
  auto expect_bad_starts = [&](const std::string& content, const std::string& name,
                               std::initializer_list<std::string> parts) {
    const fs::path path = file(content, name);
    expect_error([&] { load_starts(path); }, parts);
  };
  expect_bad_starts("[]", "e.json", {"e.json", "no start positions"});
  expect_bad_starts(R"({"waypoints": [[0, 0]]})", "w.json", {"w.json", "an object with \"starts\""});
  expect_bad_starts("[[1, 2], [3]]", "p.json", {"p.json", "starts[1] is not an array of 2 numbers"});
  expect_bad_starts("1,2\n3,inf\n", "i.csv", {"i.csv line 2", "y 'inf' is not finite"});
  expect_bad_starts("x,y\n", "h.csv", {"h.csv", "no start positions"});
  expect_bad_starts("", "z.csv", {"z.csv", "the file is empty"});
  expect_bad_starts("1 2\n", "s.tsp", {"s.tsp", "unknown file extension '.tsp'", ".json, .csv"});
}

}  // namespace
}  // namespace mrta
