// `mrta generate --random N --seed S [--clustered C [--spread X] | --family NAME] --out FILE.json`
// --family writes instance (NAME, N, S) of `mrta bench shift`, so a user can
// look at, solve or pair up exactly the instances that suite measures.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>

#include "benchmarks/suite/shift_families.hpp"
#include "cli/commands.hpp"
#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/loaders.hpp"

namespace mrta::cli {

namespace {
struct GenerateArgs {
  int waypoints = 0;
  std::uint64_t seed = 0;
  int clusters = 0;
  double spread = ClusteredDef{}.spread;
  std::string family;
  std::string out;
};
}  // namespace

void add_generate(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  auto* cmd = app.add_subcommand("generate", "Write a seeded random instance as JSON");
  cmd->add_option("--random", args->waypoints, "Number of waypoints N (uniform on [0,1)^2, NumPy-exact)")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "Seed of the generator")->capture_default_str();
  auto* clustered = cmd->add_option("--clustered", args->clusters, "Draw N points from this many Gaussian blobs instead")
                        ->check(CLI::PositiveNumber);
  cmd->add_option("--spread", args->spread, "Blob standard deviation per axis (with --clustered)")
      ->needs(clustered)
      ->capture_default_str();
  cmd->add_option("--family", args->family,
                  "Draw instance (family, N, seed) of `mrta bench shift` instead, waypoint 0 its shared depot: " +
                      fmt::format("{}", fmt::join(bench::shift_family_names(), ", ")))
      ->excludes(clustered);
  cmd->add_option("--out", args->out, "Output file (.json)")->required();
  cmd->callback([args] {
    const Instance instance =
        !args->family.empty() ? bench::shift_instance(args->family, args->waypoints, args->seed)
        : args->clusters > 0  ? clustered_instance(args->waypoints, args->seed, {args->clusters, args->spread})
                              : uniform_instance(args->waypoints, args->seed);
    save_json(instance, args->out);
    std::cout << "wrote " << args->out << " (" << instance.name << ", " << instance.size() << " waypoints)\n";
  });
}

}  // namespace mrta::cli
