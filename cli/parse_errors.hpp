// Command-line mistakes in the words of the mrta program: which subcommand,
// what was wrong, the nearest known name ("did you mean --robots?") and where
// the help is, for main to print as "mrta: error: <message>" like every other
// error.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrta::cli {

// The name in `names` nearest to `typed`: the only one it is a prefix of, or
// else the one at the smallest edit distance (insertions, deletions,
// substitutions, swaps of neighbours), if that is at most 2 and at most a
// third of the longer word. Ties: the first in `names`.
std::optional<std::string> closest_name(std::string_view typed, const std::vector<std::string>& names);

// The message for a parse error of `app` (the top-level app, after parse threw
// `error`): "<subcommand path>: <problem>[ (did you mean X?)]; see `mrta
// <path> --help`".
std::string parse_error_message(CLI::App& app, const CLI::ParseError& error);

}  // namespace mrta::cli
