// Progress of long work: a one-line bar with ETA redrawn in place on a
// terminal, plain lines every few percent in logs and CI, nothing when quiet
// (but warnings).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace mrta {

class Progress {
 public:
  // total: units of work (e.g. steps). The ETA counts from the first update,
  // so a resumed run's earlier units do not make it look faster than it is.
  // `stream` is usually stderr; a terminal gets the bar, anything else plain lines.
  Progress(std::string label, int total, std::FILE* stream = stderr, bool quiet = false);

  // Reports `done` units finished, with a short status (e.g. "cost 5.81").
  void update(int done, const std::string& status);
  void finish(const std::string& status);
  // A line "mrta: warning: <message>" that stays, above the bar on a terminal.
  // Printed when quiet too: quiet silences progress, not what went wrong.
  void warn(const std::string& message);

 private:
  std::string label_;
  int total_;
  int first_ = -1;  // units done before the first update; -1 until then
  std::FILE* stream_;
  bool quiet_, terminal_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

// "1h02m", "3m07s", "12s".
std::string format_duration(double seconds);

}  // namespace mrta
