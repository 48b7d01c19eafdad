// An exclusive lock on a training run folder, so that two `mrta train` never
// write one folder at once: flock(2) on `<dir>/.lock`, which holds the
// holder's pid. The kernel drops the lock when the holder exits, however it
// dies, so a killed run never leaves its folder locked.
#pragma once

#include <filesystem>

namespace mrta {

class RunLock {
 public:
  // Creates `dir` if needed and locks it. Held by another process (or another
  // RunLock in this one): mrta::Error "<dir>: in use by another training run (pid N)".
  explicit RunLock(const std::filesystem::path& dir);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace mrta
