#include "core/SpaceReserve.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/FileErrors.hpp"

namespace riser::core {

SpaceReserve::SpaceReserve(const std::filesystem::path& path) : m_path(path) {
  m_fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (m_fd < 0) throw WriteError(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
}

SpaceReserve::~SpaceReserve() {
  // Blocks allocated beyond the end stay allocated after the file is closed (ext4, tmpfs):
  // cutting the file at its own size gives them back.
  struct stat st {};
  if (::fstat(m_fd, &st) == 0) [[maybe_unused]]
    const int ignored = ::ftruncate(m_fd, st.st_size);
  ::close(m_fd);
}

void SpaceReserve::ensure(std::uint64_t end, std::uint64_t bytes) {
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      end + bytes > limit.rlim_cur) {
    throw WriteError(
        fmt::format("cannot write {}: File too large: the next {} bytes would pass the file-size "
                    "limit of {} bytes (ulimit -f)",
                    m_path.string(), bytes, limit.rlim_cur));
  }
  if (!m_can_allocate || bytes == 0) return;
  // From the file's size, not from `end`: space HDF5 has allocated but not written yet has
  // no disk blocks either.
  struct stat st {};
  const std::uint64_t from = ::fstat(m_fd, &st) == 0 ? std::min<std::uint64_t>(st.st_size, end) : end;
  const auto length = static_cast<off_t>(end + bytes - from);
  if (::fallocate(m_fd, FALLOC_FL_KEEP_SIZE, static_cast<off_t>(from), length) == 0) return;
  if (errno == EOPNOTSUPP || errno == ENOSYS) {
    m_can_allocate = false;  // e.g. NFS before v4.2: the limit is all that can be checked
    return;
  }
  throw WriteError(fmt::format("cannot write {}: {} (the next {} bytes could not be reserved)",
                               m_path.string(), std::strerror(errno), bytes));
}

}  // namespace riser::core
