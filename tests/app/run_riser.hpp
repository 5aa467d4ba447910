#pragma once
// Runs the riser binary of the build (RISER_BINARY) for the tests that check whole runs.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <sys/wait.h>

namespace riser::test {

/// `riser ARGS`, output discarded; the exit status, or -1 if it did not exit normally.
inline int runRiser(const std::string& args) {
  const std::string cmd = std::string(RISER_BINARY) + " " + args + " > /dev/null 2>&1";
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

/// What `riser ARGS` did: its exit status (-1 if it did not exit normally) and its output,
/// stdout and stderr together.
struct RiserResult {
  int status = -1;
  std::string output;
};

inline RiserResult runRiserCaptured(const std::string& args) {
  const std::string cmd = std::string(RISER_BINARY) + " " + args + " 2>&1";
  RiserResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int raw = ::pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

}  // namespace riser::test
