// Agent checkpoints: Agent::save / Agent::load (agents/agent.hpp) and load_agent.
//
// File format, version 1 (integers little-endian):
//   8 bytes  magic "MRTAAGNT"
//   4 bytes  uint32 format version
//   8 bytes  uint64 header length H
//   H bytes  JSON header: {"agent": "mlp", "features": 2, "robots": 3,
//            "options": {"features": "xy", "hidden": "128", "layers": "1"},
//            "waypoint_features": ["x", "y"], "robot_features": [],
//            "trained": {"objective": "sum", "depot": "none", ...},   (agents/trained_for.hpp)
//            "parameters": [{"name": "mlp.layer0.weight", "rows": 2, "cols": 128}, ...]}
//            "robots" is 0 for an agent that takes any K. The feature names are
//            the layouts of env/features.hpp the agent reads; a checkpoint whose
//            names differ from this build's layout is refused. Checkpoints from
//            before feature layouts have neither list (x, y, no tokens) nor "trained".
//   then every parameter's rows·cols IEEE-754 doubles (little-endian, row-major),
//   in header order, and nothing after them.
// The header makes a file self-describing (`head -c 400`); binary values
// round-trip exactly, so a loaded agent gives bit-identical logits.
#pragma once

#include <filesystem>
#include <memory>

#include "agents/agent.hpp"

namespace mrta {

// The agent a checkpoint holds, built by make_agent from the file's name, dims
// and options, with the file's parameters. Any problem: mrta::Error naming the file.
std::unique_ptr<Agent> load_agent(const std::filesystem::path& path);

}  // namespace mrta
