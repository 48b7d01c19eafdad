// Progress of long work: a one-line bar with ETA redrawn in place on a
// terminal, plain lines every few percent in logs and CI, nothing when quiet.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace mrta {

class Progress {
 public:
  // total: units of work (e.g. steps); first: units already done (a resumed run).
  // `stream` is usually stderr; a terminal gets the bar, anything else plain lines.
  Progress(std::string label, int total, int first = 0, std::FILE* stream = stderr, bool quiet = false);

  // Reports `done` units finished, with a short status (e.g. "cost 5.81").
  void update(int done, const std::string& status);
  void finish(const std::string& status);

 private:
  std::string label_;
  int total_, first_;
  std::FILE* stream_;
  bool quiet_, terminal_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

// "1h02m", "3m07s", "12s".
std::string format_duration(double seconds);

}  // namespace mrta
