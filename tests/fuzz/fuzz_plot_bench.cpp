// Fuzz target: a bench table (the CSV `mrta bench` writes), through
// `mrta plot bench --table FILE`, as % above search or as costs (the input picks).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fuzz_cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrta::fuzz;
  const auto table = input_file("bench.csv", data, size);
  const auto out = scratch() / "bench.svg";
  std::filesystem::remove(out);
  const char* view = choose(data, size, 2, 91) == 0 ? "gap" : "cost";
  require_absent(out, run_mrta({"plot", "bench", "--table", table.string(), "--out", out.string(), "--view", view}));
  return 0;
}
