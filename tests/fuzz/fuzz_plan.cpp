// Fuzz target: plan files (the JSON `mrta solve --json` prints), through the
// three commands that read one: `mrta rollout`, `mrta plot routes` (on the
// scenario's map, or from the plan's own fields) and `mrta export nav2`, on a
// fixed small scenario (fixed_scenario.hpp). The input picks the command.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fixed_scenario.hpp"
#include "fuzz_cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrta::fuzz;
  const std::string scenario = fixed_scenario().string();
  const auto plan = input_file("plan.json", data, size).string();
  const auto out = scratch() / "out";
  std::filesystem::remove_all(out);
  switch (choose(data, size, 4, 41)) {
    case 0:
      require_absent(out, run_mrta({"rollout", "--scenario", scenario, "--plan", plan, "--time-limit", "2",
                                    "--grid-resolution", "0.25", "--plot", out.string()}));
      break;
    case 1:
      require_absent(out, run_mrta({"plot", "routes", "--plan", plan, "--out", out.string(), "--scenario", scenario,
                                    "--grid-resolution", "0.25"}));
      break;
    case 2:
      // Without --scenario the plan's own "coordinates" (or "scenario") are drawn.
      require_absent(out, run_mrta({"plot", "routes", "--plan", plan, "--out", out.string()}));
      break;
    default:
      require_absent(out, run_mrta({"export", "nav2", "--plan", plan, "--scenario", scenario, "--out", out.string(),
                                    "--grid-resolution", "0.25"}));
  }
  return 0;
}
