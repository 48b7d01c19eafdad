// `--config FILE` for a subcommand: its flags read from a TOML file (CLI11's
// reader), keys named as the long flags without dashes ("lr = 0.002",
// "agent-option = ["dim=64"]"). A flag given on the command line overrides the
// file. CLI11 2.1 reads config files for the top-level app only, so a
// subcommand applies its own here, in its callback, before reading its flags.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace mrta::cli {

// Adds `--config FILE` to cmd; its value is written to `path`.
CLI::Option* add_config_option(CLI::App& cmd, std::string& path);

// Applies the file's values to cmd's options that the command line left unset.
// Unreadable file, a key no flag of cmd has, or a bad value: mrta::Error naming
// the file and the key.
void apply_config_file(CLI::App& cmd, const std::string& path);

}  // namespace mrta::cli
