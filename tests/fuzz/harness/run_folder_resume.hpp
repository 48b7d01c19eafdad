// The run-folder targets' one body: a small real training run (made once per
// process), a copy of it with one file replaced by the input, and
// `mrta train --resume` on the copy. A resume that fails must leave every
// other file of the folder as it was.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mrta::fuzz {

// The files of the run folder a target may replace, relative to the folder:
// "config.json", "checkpoints/latest.json", "checkpoints/step-0000002.state", ...
// `file` is one of them. Aborts if a failed resume changed another file.
void resume_with(const std::string& file, const std::uint8_t* data, std::size_t size);

}  // namespace mrta::fuzz
