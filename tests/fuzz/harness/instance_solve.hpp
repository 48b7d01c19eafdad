// The instance targets' one body: the input as an instance file of the given
// extension, through `mrta solve --instance FILE ... --json --plot FILE`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace mrta::fuzz {

// `extension`: ".tsp", ".json" or ".csv", which picks the loader as the CLI does.
void solve_instance(const std::string& extension, const std::uint8_t* data, std::size_t size);

}  // namespace mrta::fuzz
