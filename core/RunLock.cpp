#include "core/RunLock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <stdexcept>
#include <string>

namespace riser::core {
namespace {

constexpr const char* LOCK_FILE = "run.lock";

/// The process id written in the lock file, or 0 if it cannot be read.
long recordedProcess(const std::filesystem::path& path) {
  std::ifstream in(path);
  long pid = 0;
  in >> pid;
  return pid;
}

}  // namespace

RunLock::RunLock(const std::filesystem::path& dir) : m_path(dir / LOCK_FILE) {
  // O_CLOEXEC: a program the run starts (plot.py) must not inherit, and so keep, the lock.
  m_fd = ::open(m_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (m_fd < 0) throw std::runtime_error("cannot create " + m_path.string());
  if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(m_fd);
    m_fd = -1;
    if (error != EWOULDBLOCK) throw std::runtime_error("cannot lock " + m_path.string());
    throw std::runtime_error(dir.string() + " is being written by a running riser (process " +
                             std::to_string(recordedProcess(m_path)) +
                             "); wait for it to end or stop it first");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(m_fd, 0) != 0 ||
      ::write(m_fd, pid.data(), pid.size()) != static_cast<ssize_t>(pid.size())) {
    ::close(m_fd);
    m_fd = -1;
    throw std::runtime_error("cannot write " + m_path.string());
  }
}

RunLock::~RunLock() {
  if (m_fd < 0) return;
  // Remove the file while still holding the lock, so that no other process takes a lock on
  // a file that is about to disappear.
  std::error_code ignored;
  std::filesystem::remove(m_path, ignored);
  ::close(m_fd);
}

std::optional<long> RunLock::holder(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / LOCK_FILE;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // also releases the shared lock if it was taken
  if (!held) return std::nullopt;
  return recordedProcess(path);
}

}  // namespace riser::core
