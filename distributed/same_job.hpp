// Ranks that must run one job: the same build, the same settings, the same
// weights. Checked once at the start (and after loading a checkpoint), so a
// mismatch is an error on every rank, never a silent divergence.
#pragma once

#include <string>
#include <string_view>

#include "distributed/communicator.hpp"

namespace mrta::distributed {

// Collective. `description` is this rank's account of `what` (text, one
// setting per line); if any rank's differs from rank 0's, every rank throws
// mrta::Error naming the rank and its first differing line.
void check_same_job(Communicator& comm, std::string_view what, const std::string& description);

// A fingerprint of the running executable (FNV-1a of /proc/self/exe, hex, hashed once), so
// ranks started from different builds are told apart; "unknown" where the file cannot be read.
std::string build_fingerprint();

// FNV-1a 64 of bytes, as 16 hex digits: a cheap fingerprint, not a security hash.
std::string fnv1a_hex(std::string_view bytes);

}  // namespace mrta::distributed
