#include "instance_solve.hpp"

#include <filesystem>

#include "fuzz_cli.hpp"
#include "solve_variants.hpp"

namespace mrta::fuzz {

void solve_instance(const std::string& extension, const std::uint8_t* data, std::size_t size) {
  const auto instance = input_file("instance" + extension, data, size);
  const auto picture = scratch() / "routes.svg";
  std::filesystem::remove(picture);
  std::vector<std::string> args{"solve", "--instance", instance.string(), "--json", "--plot", picture.string()};
  // A TSPLIB file's own rounding is a distance of its own.
  if (extension == ".tsp" && choose(data, size, 2, 11) == 0) args.insert(args.end(), {"--distance", "tsplib"});
  const auto variant = solve_variant(data, size, true);
  args.insert(args.end(), variant.begin(), variant.end());
  require_absent(picture, run_mrta(args));
}

}  // namespace mrta::fuzz
