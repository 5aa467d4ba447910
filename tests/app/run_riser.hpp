#pragma once
// Runs the riser binary of the build (RISER_BINARY) for the tests that check whole runs.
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

}  // namespace riser::test
