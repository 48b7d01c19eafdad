#include "learners/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

namespace mrta {

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

Progress::Progress(std::string label, int total, std::FILE* stream, bool quiet)
    : label_(std::move(label)),
      total_(total),
      stream_(stream),
      quiet_(quiet),
      terminal_(::isatty(::fileno(stream)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void Progress::update(int done, const std::string& status) {
  if (quiet_ || total_ <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (first_ < 0) {
    first_ = done - 1;  // the first update reports one unit finished since start
  }
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const int percent = static_cast<int>(100LL * done / total_);
  const int since = done - first_;
  const double eta = since > 0 ? elapsed / since * (total_ - done) : 0.0;
  if (terminal_) {
    // Redraw at most ten times a second: a terminal is slower than a fast loop.
    if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    constexpr int width = 30;
    const int filled = width * done / total_;
    fmt::print(stream_, "\r{} [{}{}] {}/{} {:3}% ETA {} {}\x1b[K", label_, std::string(filled, '#'),
               std::string(width - filled, '.'), done, total_, percent, format_duration(eta), status);
  } else {
    // Logs: one line per 10 %, so a long run stays readable.
    if (percent / 10 == last_percent_ / 10 && done < total_) return;
    fmt::print(stream_, "{} {}/{} ({}%) elapsed {} ETA {} {}\n", label_, done, total_, percent,
               format_duration(elapsed), format_duration(eta), status);
  }
  last_percent_ = percent;
  std::fflush(stream_);
}

void Progress::finish(const std::string& status) {
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  fmt::print(stream_, "{}{} done in {} {}\n", terminal_ ? "\r\x1b[K" : "", label_, format_duration(elapsed), status);
  std::fflush(stream_);
}

void Progress::warn(const std::string& message) {
  // On a terminal the bar is cleared first and redrawn by the next update.
  fmt::print(stream_, "{}mrta: warning: {}\n", terminal_ ? "\r\x1b[K" : "", message);
  last_draw_ = {};
  std::fflush(stream_);
}

}  // namespace mrta
