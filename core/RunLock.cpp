#include "core/RunLock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace riser::core {
namespace {

constexpr const char* RUN_LOCK = "run.lock";
constexpr const char* SWEEP_LOCK = "sweep.lock";

/// The process id written in the lock file, or 0 if it cannot be read.
long recordedProcess(const std::filesystem::path& path) {
  std::ifstream in(path);
  long pid = 0;
  in >> pid;
  return pid;
}

/// True if `path` still names the file open as `fd`.
bool namesFile(const std::filesystem::path& path, int fd) {
  struct stat open_file {
  }, named{};
  return ::fstat(fd, &open_file) == 0 && ::stat(path.c_str(), &named) == 0 &&
         open_file.st_dev == named.st_dev && open_file.st_ino == named.st_ino;
}

}  // namespace

RunLock::RunLock(const std::filesystem::path& dir, LockScope scope)
    : m_dir(dir), m_path(dir / (scope == LockScope::Run ? RUN_LOCK : SWEEP_LOCK)), m_scope(scope) {
  while (!tryLock()) {
  }
  if (m_scope == LockScope::SweepCase) return;  // several holders: no one process to name
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(m_fd, 0) != 0 ||
      ::write(m_fd, pid.data(), pid.size()) != static_cast<ssize_t>(pid.size())) {
    const int error = errno;
    ::close(m_fd);
    m_fd = -1;
    throw std::runtime_error("cannot write " + m_path.string() + ": " + std::strerror(error));
  }
}

bool RunLock::tryLock() {
  // O_CLOEXEC: a program the run starts (plot.py, a sweep's cases) must not inherit, and so
  // keep, the lock.
  m_fd = ::open(m_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (m_fd < 0) throw std::runtime_error("cannot create " + m_path.string() + ": " + std::strerror(errno));
  const int operation = m_scope == LockScope::SweepCase ? LOCK_SH : LOCK_EX;
  // holder() (riser status, riser post) takes a shared lock for a moment to look: a few
  // tries over 0.1 s let such a look pass instead of refusing the run.
  int error = 0;
  for (int attempt = 0; attempt < 10; ++attempt) {
    error = ::flock(m_fd, operation | LOCK_NB) == 0 ? 0 : errno;
    if (error != EWOULDBLOCK) break;
    ::usleep(10000);
  }
  if (error != 0) {
    ::close(m_fd);
    m_fd = -1;
    refuse(error);
  }
  // The holder before us removes the file as it lets go. If it did so between our open and
  // our flock, we hold a lock on a file nobody else will open, and a third process may lock
  // the new file at the same time as we run (found by RunLock.OneHolderAtATime: 20 double
  // holders in 3000). Only a lock on the file the path names now counts.
  if (namesFile(m_path, m_fd)) return true;
  ::close(m_fd);
  m_fd = -1;
  return false;
}

void RunLock::refuse(int error) const {
  if (error != EWOULDBLOCK)
    throw std::runtime_error("cannot lock " + m_path.string() + ": " + std::strerror(error));
  const long pid = recordedProcess(m_path);
  const std::string who = pid > 0 ? " (process " + std::to_string(pid) + ")" : "";
  switch (m_scope) {
    case LockScope::Run:
      throw std::runtime_error(m_dir.string() + " is being written by a running riser" + who +
                               "; wait for it to end or stop it first");
    case LockScope::Sweep:
      throw std::runtime_error(m_dir.string() + " is in use by another riser sweep" +
                               (pid > 0 ? who : " (cases of a job array: riser sweep --case)") +
                               "; wait for it to end or stop it first");
    case LockScope::SweepCase:
      throw std::runtime_error(m_dir.string() + " is in use by a running riser sweep" + who +
                               "; wait for it to end or stop it first");
  }
  throw std::logic_error("RunLock: unknown scope");
}

RunLock::~RunLock() {
  if (m_fd < 0) return;
  // An exclusive holder removes the file while still holding the lock; whoever opened it
  // meanwhile finds it gone once it gets the lock (tryLock), and starts again. Shared
  // holders leave it: another may still hold it.
  if (m_scope != LockScope::SweepCase) {
    std::error_code ignored;
    std::filesystem::remove(m_path, ignored);
  }
  ::close(m_fd);
}

std::optional<long> RunLock::holder(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / RUN_LOCK;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // also releases the shared lock if it was taken
  if (!held) return std::nullopt;
  return recordedProcess(path);
}

}  // namespace riser::core
