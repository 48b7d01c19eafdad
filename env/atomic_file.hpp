// Writing a file so that it appears whole or not at all: a crash or a full
// disk never leaves a half-written file where a good one was.
#pragma once

#include <filesystem>
#include <string_view>

namespace mrta {

// Writes `content` to a temporary file beside `path`, then renames it over
// `path`. Throws mrta::Error naming the path if any step fails; `path` is then untouched.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// create_directories, with a failure (a read-only disk, a file in the way) as
// mrta::Error "<dir>: cannot create the folder (...)".
void create_folder(const std::filesystem::path& dir);

// Removes the temporaries write_file_atomically leaves in `dir` when its process
// is killed mid-write ("<name>.tmp.<pid>.<n>") whose pid is no longer running.
// Another live process's temporaries, and any other file, are left alone.
void remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace mrta
