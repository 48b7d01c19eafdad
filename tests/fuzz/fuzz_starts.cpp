// Fuzz target: per-robot start files (JSON [[x,y],...] or CSV; the input picks
// the extension), through `mrta solve --random 30 --seed 1 --starts FILE` with
// an allocator and planner chosen by the input (solve_variants.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fuzz_cli.hpp"
#include "solve_variants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrta::fuzz;
  const char* extension = choose(data, size, 2, 21) == 0 ? "starts.json" : "starts.csv";
  const auto starts = input_file(extension, data, size);
  const auto picture = scratch() / "routes.svg";
  std::filesystem::remove(picture);
  std::vector<std::string> args{"solve",   "--random", "30", "--seed", "1", "--starts", starts.string(),
                                "--json", "--plot",   picture.string()};
  const auto variant = solve_variant(data, size, false);
  args.insert(args.end(), variant.begin(), variant.end());
  require_absent(picture, run_mrta(args));
  return 0;
}
