#pragma once
/// \file The lock of a run directory (`run.lock`, held by the process that writes the run)
/// and of a sweep directory (`sweep.lock`).
///
/// A run's files alone cannot tell a running run from one whose process was killed: both
/// have `run.h5.partial` with status "running". The writer therefore holds an advisory lock
/// (flock) on `run.lock` from the moment it opens the output until the run ends; the kernel
/// drops the lock when the process dies, however it dies, so a crashed run never leaves a
/// directory locked. The file holds the writer's process id, for messages.
///
/// A sweep holds `sweep.lock` in its directory the same way, so that a second sweep cannot
/// rewrite the manifest of a running one. The cases of one sweep run as separate processes
/// where a Slurm job array runs them (`riser sweep --case K`): they share the lock, and a
/// whole sweep is refused while any of them holds it (and the other way round).

#include <filesystem>
#include <optional>

namespace riser::core {

/// Who takes the lock of a directory.
enum class LockScope {
  Run,        ///< the writer of one run: run.lock, exclusive
  Sweep,      ///< a whole sweep (`riser sweep FILE`): sweep.lock, exclusive
  SweepCase,  ///< one case of a sweep (`riser sweep FILE --case K`): sweep.lock, shared
};

class RunLock {
 public:
  /// Takes the lock of `dir` (creating its lock file). Throws std::runtime_error, naming the
  /// process, if another process holds it: two writers would corrupt the run or the sweep.
  explicit RunLock(const std::filesystem::path& dir, LockScope scope = LockScope::Run);
  /// Releases the lock; an exclusive holder also removes the lock file.
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

  /// The process id of the writer of the run in `dir` while it runs; nothing for a run no
  /// process writes (finished, killed or crashed) or a directory without a run.
  static std::optional<long> holder(const std::filesystem::path& dir);

 private:
  /// Opens and locks the lock file; false if the file was replaced meanwhile (try again).
  bool tryLock();
  [[noreturn]] void refuse(int error) const;

  std::filesystem::path m_dir;
  std::filesystem::path m_path;
  LockScope m_scope;
  int m_fd = -1;
};

}  // namespace riser::core
