#include "fixed_scenario.hpp"

#include <fstream>

#include "fuzz_cli.hpp"

namespace mrta::fuzz {

const std::filesystem::path& fixed_scenario() {
  static const std::filesystem::path path = [] {
    const auto file = scratch() / "fixed-scenario.json";
    std::ofstream(file) << R"({
  "name": "small",
  "workspace": {"width": 6.0, "height": 4.0},
  "obstacles": [{"type": "rectangle", "center": [3.0, 2.0], "size": [1.0, 1.0]}],
  "robots": [{"x": 0.5, "y": 0.5, "yaw_deg": 0}, {"x": 5.5, "y": 0.5, "yaw_deg": 180}],
  "waypoints": [{"x": 1.5, "y": 3.0}, {"x": 4.5, "y": 3.0, "heading_deg": 90}, {"x": 1.0, "y": 1.8}, {"x": 5.0, "y": 1.5}]
})";
    return file;
  }();
  return path;
}

}  // namespace mrta::fuzz
