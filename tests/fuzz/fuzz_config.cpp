// Fuzz target: `--config` files (TOML or INI, as CLI11 reads them), through
// `mrta train --config FILE` for one small step. The command line pins what
// makes a run long (steps, batch, N, K, validation size, threads), as flags
// override the file; everything else the file sets is the input's.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fuzz_cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrta::fuzz;
  const auto config = input_file(choose(data, size, 2, 81) == 0 ? "run.toml" : "run.ini", data, size);
  const auto out = scratch() / "config-run";
  std::filesystem::remove_all(out);
  const Run trained = run_mrta({"train", "--config", config.string(), "--out", out.string(), "--steps", "1", "--batch",
                                "2", "--waypoints", "8", "--robots", "2", "--validation-size", "1", "--threads", "1",
                                "--quiet"});
  require_absent(out, trained);
  return 0;
}
