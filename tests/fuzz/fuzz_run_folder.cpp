// Fuzz target: a run folder's records, checkpoints/latest.json, config.json,
// metrics.csv or validation.csv, through `mrta train --resume` on a small real
// run (run_folder_resume.hpp). The input's first bytes say which file it looks
// like; one that looks like none replaces a file its hash picks.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_cli.hpp"
#include "run_folder_resume.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrta::fuzz;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  static const char* const files[] = {"checkpoints/latest.json", "config.json", "metrics.csv", "validation.csv"};
  std::size_t file = choose(data, size, 4, 71);
  if (bytes.starts_with("{\"agent\":\"step-")) file = 0;
  else if (bytes.starts_with("{")) file = 1;
  else if (bytes.starts_with("step,mean_cost")) file = 2;
  else if (bytes.starts_with("step,distribution")) file = 3;
  resume_with(files[file], data, size);
  return 0;
}
