#include "cli/config_file.hpp"

#include <filesystem>

#include "env/error.hpp"

namespace mrta::cli {

CLI::Option* add_config_option(CLI::App& cmd, std::string& path) {
  return cmd.add_option("--config", path,
                        "Read flags from this TOML file (keys are the flag names without --); "
                        "flags on the command line override it");
}

void apply_config_file(CLI::App& cmd, const std::string& path) {
  if (path.empty()) return;
  if (!std::filesystem::is_regular_file(path)) throw Error("--config " + path + ": no such file");
  std::vector<CLI::ConfigItem> items;
  try {
    items = CLI::ConfigTOML().from_file(path);
  } catch (const CLI::Error& e) {
    throw Error("--config " + path + ": " + e.what());
  }
  for (const CLI::ConfigItem& item : items) {
    const std::string key = item.fullname();
    CLI::Option* option = key == "config" ? nullptr : cmd.get_option_no_throw("--" + key);
    if (option == nullptr)
      throw Error("--config " + path + ": unknown key '" + key.substr(0, 60) + "' (keys are the flags of mrta " +
                  cmd.get_name() + " without --)");
    if (option->count() > 0) continue;  // the command line wins
    try {
      for (const auto& input : item.inputs) option->add_result(input);
      option->run_callback();
    } catch (const CLI::Error& e) {
      throw Error("--config " + path + ": key '" + key + "': " + e.what());
    }
  }
}

}  // namespace mrta::cli
