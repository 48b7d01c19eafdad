#include "learners/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include "env/atomic_file.hpp"
#include "env/error.hpp"

namespace mrta {

RunLock::RunLock(const std::filesystem::path& dir) {
  create_folder(dir);
  const std::filesystem::path path = dir / ".lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw Error(dir.string() + ": cannot lock the run folder (" + std::generic_category().message(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    char pid[32] = {};
    const ssize_t got = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (why == EWOULDBLOCK)
      throw Error(dir.string() + ": in use by another training run (pid " +
                  (got > 0 ? std::string(pid, static_cast<std::size_t>(got)) : std::string("unknown")) + ")");
    throw Error(dir.string() + ": cannot lock the run folder (" + std::generic_category().message(why) + ")");
  }
  const std::string mine = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, mine.data(), mine.size(), 0) != static_cast<ssize_t>(mine.size())) {
    ::close(fd_);
    throw Error(dir.string() + ": cannot write the run folder's lock file " + path.string());
  }
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace mrta
