// Fuzz target: rollout scenario files (JSON), through `mrta solve --scenario
// FILE --json` (Euclidean or grid distances, free or fixed depots), and a plan
// that solves then through `mrta rollout` or `mrta export nav2` on the same
// scenario, as a user's pipeline would.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "fuzz_cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrta::fuzz;
  const auto pick = [&](std::size_t options, std::uint64_t salt) { return choose(data, size, options, salt); };
  const auto scenario = input_file("scenario.json", data, size);
  std::vector<std::string> solve{"solve", "--scenario", scenario.string(), "--json"};
  // --robots overrides the scenario's count of start poses; most runs keep it.
  if (pick(4, 31) == 0) solve.insert(solve.end(), {"--robots", "2"});
  if (pick(2, 32) == 0) solve.insert(solve.end(), {"--distance", "grid", "--grid-resolution", "0.25"});
  if (pick(2, 33) == 0) solve.push_back("--from-starts");
  const Run solved = run_mrta(solve);
  if (solved.exit_code != 0) return 0;

  const auto plan = scratch() / "plan.json";
  std::ofstream(plan, std::ios::trunc) << solved.out;
  if (pick(2, 34) == 0) {
    const auto trace = scratch() / "trace.csv";
    std::filesystem::remove(trace);
    const Run driven = run_mrta({"rollout", "--scenario", scenario.string(), "--plan", plan.string(), "--time-limit",
                                 "2", "--grid-resolution", "0.25", "--json", "--trace", trace.string()});
    require_absent(trace, driven);
  } else {
    const auto out = scratch() / "nav2";
    std::filesystem::remove_all(out);
    const Run exported = run_mrta({"export", "nav2", "--plan", plan.string(), "--scenario", scenario.string(), "--out",
                                   out.string(), "--grid-resolution", "0.25"});
    require_absent(out, exported);
  }
  return 0;
}
