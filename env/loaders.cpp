// Format dispatch by file extension.
#include "env/loaders.hpp"

#include <algorithm>
#include <cctype>

#include "env/load_points.hpp"
#include "env/text_parse.hpp"

namespace mrta {

namespace {
std::string extension_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void unknown_format(const std::filesystem::path& path, const std::string& known) {
  const std::string ext = path.extension().string();
  text::fail(path.string(), 0,
             (ext.empty() ? std::string("no file extension") : "unknown file extension '" + ext + "'") +
                 " (known: " + known + ")");
}
}  // namespace

Instance load_instance(const std::filesystem::path& path) {
  const std::string ext = extension_of(path);
  if (ext == ".tsp") return load_tsplib(path);
  if (ext == ".json") return load_json(path);
  if (ext == ".csv") return load_csv(path);
  unknown_format(path, ".tsp, .json, .csv");
}

Points load_starts(const std::filesystem::path& path) {
  const std::string ext = extension_of(path);
  Points starts;
  if (ext == ".json")
    starts = load_json_starts(path);
  else if (ext == ".csv")
    starts = load_csv_points(path);
  else
    unknown_format(path, ".json, .csv");
  if (starts.rows() == 0) text::fail(path.string(), 0, "no start positions");
  return starts;
}

}  // namespace mrta
