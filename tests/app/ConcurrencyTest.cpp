// Issue #24, concurrent runs: two `riser run` or two `riser sweep` on one output directory.
// The second is refused with a message naming the first, the first goes on untouched, and a
// killed one leaves nothing that refuses the next.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/RunLock.hpp"
#include "run_riser.hpp"

namespace fs = std::filesystem;
using riser::core::RunLock;
using riser::test::runRiserCaptured;

namespace {

const std::string TINY = std::string(RISER_TEST_DATA) + "/tiny_riser.yaml";

/// Starts `riser ARGS` as a child process (output to `log`); returns its process id.
pid_t startRiser(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  const int out = ::open(log.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
  ::dup2(out, STDOUT_FILENO);
  ::dup2(out, STDERR_FILENO);
  std::vector<char*> argv{const_cast<char*>(RISER_BINARY)};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(RISER_BINARY, argv.data());
  ::_exit(127);
}

/// Polls `done` every 50 ms for up to two minutes.
template <class Done>
bool waitUntil(Done done) {
  for (int k = 0; k < 2400; ++k) {
    if (done()) return true;
    ::usleep(50000);
  }
  return false;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

bool alive(pid_t pid) { return ::waitpid(pid, nullptr, WNOHANG) == 0; }

void killAndReap(pid_t pid) {
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

}  // namespace

TEST(Cli, ASecondRunOfTheSameDirectoryIsRefusedAndAKilledOneBlocksNothing) {
  const fs::path dir = fs::temp_directory_path() / "riser_two_runs";
  fs::remove_all(dir);
  const pid_t first = startRiser({"run", TINY, "--out", dir.string(), "--no-post", "--threads", "1", "--set",
                                  "run.end_time=100", "--set", "run.checkpoint_interval=5ms"},
                                 fs::temp_directory_path() / "riser_two_runs.log");
  ASSERT_TRUE(waitUntil([&] { return fs::exists(dir / "checkpoint.h5") && RunLock::holder(dir) == first; }));
  const std::string refused = dir.string() + " is being written by a running riser (process " +
                              std::to_string(first) + "); wait for it to end or stop it first";
  for (const std::string& second : {"run " + TINY + " --out " + dir.string() + " --overwrite --no-post",
                                    "run --restart " + dir.string() + " --no-post"}) {
    const auto r = runRiserCaptured(second);
    EXPECT_EQ(r.status, 1) << second << ": " << r.output;
    EXPECT_NE(r.output.find(refused), std::string::npos) << second << ": " << r.output;
  }
  EXPECT_TRUE(alive(first));  // the first run goes on, still the writer of its files
  EXPECT_EQ(RunLock::holder(dir), first);
  EXPECT_TRUE(fs::exists(dir / "run.h5.partial"));
  EXPECT_EQ(slurp(dir / "run.log").find("--overwrite"), std::string::npos);
  // Killed, it leaves run.lock behind but no lock: a new run takes the directory.
  killAndReap(first);
  EXPECT_TRUE(fs::exists(dir / "run.lock"));
  const auto next = runRiserCaptured("run " + TINY + " --out " + dir.string() +
                                     " --overwrite --no-post --set run.end_time=4ms --set run.parcel_snapshot_interval=2ms");
  EXPECT_EQ(next.status, 0) << next.output;
}

TEST(Sweep, ASecondSweepOfTheSameDirectoryIsRefusedAndAKilledOneBlocksNothing) {
  const fs::path dir = fs::temp_directory_path() / "riser_two_sweeps";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(TINY, dir / "tiny.yaml");
  std::ofstream(dir / "sweep.yaml") << "base: tiny.yaml\noutput: " << (dir / "out").string()
                                    << "\nset: {run.end_time: 100, run.checkpoint_interval: 5ms}\n"
                                       "axes:\n  cohesion.hamaker: [1e-19, 2e-19]\n";
  const std::string sweep = (dir / "sweep.yaml").string();
  const pid_t first = startRiser({"sweep", sweep, "-j", "1"}, dir / "first.log");
  const fs::path manifest = dir / "out" / "manifest.json";
  ASSERT_TRUE(waitUntil([&] {
    return fs::exists(manifest) && slurp(manifest).find("\"running\"") != std::string::npos &&
           fs::exists(dir / "out" / "hamaker=1e-19" / "checkpoint.h5");
  }));
  const std::string before = slurp(manifest);
  const auto second = runRiserCaptured("sweep " + sweep + " -j 1");
  EXPECT_EQ(second.status, 1) << second.output;
  EXPECT_NE(second.output.find((dir / "out").string() + " is in use by another riser sweep (process " +
                               std::to_string(first) + ")"),
            std::string::npos)
      << second.output;
  const auto task = runRiserCaptured("sweep " + sweep + " --case 1");  // as a Slurm array task would
  EXPECT_EQ(task.status, 1) << task.output;
  EXPECT_NE(task.output.find("is in use by a running riser sweep (process " + std::to_string(first) + ")"),
            std::string::npos)
      << task.output;
  EXPECT_EQ(slurp(manifest), before);  // neither touched the running sweep's manifest
  EXPECT_TRUE(alive(first));
  // Killed, the sweep's lock goes with it; its running case stops (SIGTERM from the sweep's
  // death) and a new sweep waits for it before taking the case over.
  killAndReap(first);
  const auto next = runRiserCaptured("sweep " + sweep + " -j 1 --set run.end_time=4ms --set run.parcel_snapshot_interval=2ms");
  EXPECT_EQ(next.status, 0) << next.output;
  const auto cases = nlohmann::json::parse(slurp(manifest))["cases"];
  for (const auto& c : cases) EXPECT_EQ(c["state"], "done") << c.dump();
}
