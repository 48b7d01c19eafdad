// Fuzz target: agent checkpoints (.agent), through `mrta solve --agent FILE`
// on a seeded instance, with K, depot mode, samples, augmentation and --force
// chosen by the input.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fuzz_cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrta::fuzz;
  const auto pick = [&](std::size_t options, std::uint64_t salt) { return choose(data, size, options, salt); };
  const auto agent = input_file("model.agent", data, size);
  const auto picture = scratch() / "routes.svg";
  std::filesystem::remove(picture);
  std::vector<std::string> args{"solve", "--agent",  agent.string(), "--random", "12", "--seed", "1",
                                "--robots", std::to_string(2 + pick(3, 51)), "--json", "--plot", picture.string()};
  if (pick(2, 52) == 0) args.push_back("--force");
  if (pick(2, 53) == 0) args.insert(args.end(), {"--objective", "max", "--depot", "0"});
  if (pick(3, 54) == 0) args.insert(args.end(), {"--samples", "4"});
  if (pick(3, 55) == 0) args.insert(args.end(), {"--augment", "8"});
  require_absent(picture, run_mrta(args));
  return 0;
}
