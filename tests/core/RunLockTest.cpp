// The locks of run and sweep directories (issue #24, concurrent runs): one writer at a time,
// however the processes race, a sweep against its cases, and no lock left by a killed holder.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/RunLock.hpp"

using namespace riser::core;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Takes and releases the lock of `dir` again and again for `seconds`; whenever it holds
/// it, claims `dir/holder` (O_EXCL), which fails if another process holds the lock too.
/// Returns how often that happened.
int contend(const fs::path& dir, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int double_holders = 0;
  while (std::chrono::steady_clock::now() < end) {
    try {
      const RunLock lock(dir);
      const int fd = ::open((dir / "holder").c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
      if (fd < 0) {
        ++double_holders;
        continue;
      }
      ::close(fd);
      ::unlink((dir / "holder").c_str());
    } catch (const std::runtime_error&) {
      // refused: someone else holds it, as it should be
    }
  }
  return double_holders;
}

/// The message of the refusal of a lock of `dir` in `scope`, or "" if it was granted.
std::string refusal(const fs::path& dir, LockScope scope) {
  try {
    const RunLock lock(dir, scope);
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

}  // namespace

// Processes that take the lock as another lets go must never hold it together. Before issue
// #24 they did (20 double holders in 3000 holds): a process that had opened run.lock just
// before its holder removed it then locked the removed file, while a third locked the new one.
TEST(RunLock, OneHolderAtATimeHoweverTheyRace) {
  const fs::path dir = freshDir("riser_runlock_race");
  constexpr int PROCESSES = 4;
  pid_t children[PROCESSES];
  for (pid_t& child : children) {
    child = ::fork();
    if (child == 0) ::_exit(std::min(contend(dir, 3.0), 255));
  }
  int double_holders = 0;
  for (const pid_t child : children) {
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    double_holders += WEXITSTATUS(status);
  }
  EXPECT_EQ(double_holders, 0);
}

// A whole sweep excludes its cases run elsewhere (Slurm array tasks) and another sweep; the
// cases share the lock with each other.
TEST(RunLock, ASweepExcludesAnotherSweepAndCasesRunElsewhere) {
  const fs::path dir = freshDir("riser_runlock_sweep");
  {
    const RunLock sweep(dir, LockScope::Sweep);
    EXPECT_NE(refusal(dir, LockScope::Sweep)
                  .find("is in use by another riser sweep (process " + std::to_string(::getpid()) + ")"),
              std::string::npos);
    EXPECT_NE(refusal(dir, LockScope::SweepCase).find("is in use by a running riser sweep"),
              std::string::npos);
    EXPECT_EQ(refusal(dir, LockScope::Run), "");  // run.lock is another file: the cases' own runs
  }
  {
    const RunLock first_case(dir, LockScope::SweepCase);
    EXPECT_EQ(refusal(dir, LockScope::SweepCase), "");
    EXPECT_NE(refusal(dir, LockScope::Sweep).find("cases of a job array"), std::string::npos);
  }
  EXPECT_EQ(refusal(dir, LockScope::Sweep), "");
}

// The kernel drops the lock of a process however it dies: a killed run or sweep leaves its
// lock file, but not the lock, behind.
TEST(RunLock, AKilledHolderLeavesNoLockBehind) {
  for (const LockScope scope : {LockScope::Run, LockScope::Sweep}) {
    const fs::path dir = freshDir("riser_runlock_killed");
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    if (child == 0) {
      const RunLock lock(dir, scope);
      [[maybe_unused]] const auto written = ::write(ready[1], "x", 1);
      ::pause();
    }
    char c = 0;
    ASSERT_EQ(::read(ready[0], &c, 1), 1);
    EXPECT_NE(refusal(dir, scope), "");
    if (scope == LockScope::Run) {
      EXPECT_EQ(RunLock::holder(dir), std::optional<long>(child));
    }
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    EXPECT_TRUE(fs::exists(dir / (scope == LockScope::Run ? "run.lock" : "sweep.lock")));
    EXPECT_FALSE(RunLock::holder(dir).has_value());
    EXPECT_EQ(refusal(dir, scope), "");
    ::close(ready[0]);
    ::close(ready[1]);
  }
}
