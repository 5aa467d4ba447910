#pragma once
/// \file The lock of a run directory: `run.lock`, held by the process that writes the run.
///
/// A run's files alone cannot tell a running run from one whose process was killed: both
/// have `run.h5.partial` with status "running". The writer therefore holds an advisory lock
/// (flock) on `run.lock` from the moment it opens the output until the run ends; the kernel
/// drops the lock when the process dies, however it dies. The file holds the writer's
/// process id, for messages.

#include <filesystem>
#include <optional>

namespace riser::core {

class RunLock {
 public:
  /// Takes the lock of `dir` (creating `dir/run.lock`). Throws std::runtime_error, naming the
  /// process, if another process holds it: two writers would corrupt the run.
  explicit RunLock(const std::filesystem::path& dir);
  /// Releases the lock and removes `run.lock`.
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

  /// The process id of the writer of the run in `dir` while it runs; nothing for a run no
  /// process writes (finished, killed or crashed) or a directory without a run.
  static std::optional<long> holder(const std::filesystem::path& dir);

 private:
  std::filesystem::path m_path;
  int m_fd = -1;
};

}  // namespace riser::core
