// Fuzz target: a run's checkpoint, the optimiser state (step-N.state) or the
// weights beside it (step-N.agent), through `mrta train --resume` on a small
// real run (run_folder_resume.hpp). An input that starts as an agent file does
// (with the magic "MRTAAGNT") replaces the weights; any other, the state.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "run_folder_resume.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const bool weights = bytes.substr(0, 8) == "MRTAAGNT";
  mrta::fuzz::resume_with(weights ? "checkpoints/step-0000002.agent" : "checkpoints/step-0000002.state", data, size);
  return 0;
}
