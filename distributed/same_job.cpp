#include "distributed/same_job.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <vector>

namespace mrta::distributed {

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string shortened(const std::string& line) { return line.size() > 120 ? line.substr(0, 117) + "..." : line; }

}  // namespace

void check_same_job(Communicator& comm, std::string_view what, const std::string& description) {
  const std::vector<std::string> all = comm.exchange(description);
  for (std::size_t r = 1; r < all.size(); ++r) {
    if (all[r] == all[0]) continue;
    const auto mine = lines_of(all[r]), first = lines_of(all[0]);
    std::size_t i = 0;
    while (i < mine.size() && i < first.size() && mine[i] == first[i]) ++i;
    throw Error(fmt::format("rank {} of {} runs another job than rank 0: its {} differs at line {} ('{}' against "
                            "rank 0's '{}'); start every rank with the same build and arguments",
                            r, all.size(), what, i + 1, i < mine.size() ? shortened(mine[i]) : "(end)",
                            i < first.size() ? shortened(first[i]) : "(end)"));
  }
}

std::string fnv1a_hex(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char byte : bytes) {
    hash ^= byte;
    hash *= 1099511628211ull;
  }
  return fmt::format("{:016x}", hash);
}

std::string build_fingerprint() {
  // Once per process: the executable does not change under it, and hashing it takes a while.
  static const std::string fingerprint = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    if (!in) return std::string("unknown");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return fnv1a_hex(bytes.view());
  }();
  return fingerprint;
}

}  // namespace mrta::distributed
