// Fuzz target: a run's metrics.csv, through `mrta plot curve --metrics FILE`.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fuzz_cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrta::fuzz;
  const auto metrics = input_file("metrics.csv", data, size);
  const auto out = scratch() / "curve.svg";
  std::filesystem::remove(out);
  require_absent(out, run_mrta({"plot", "curve", "--metrics", metrics.string(), "--out", out.string()}));
  return 0;
}
