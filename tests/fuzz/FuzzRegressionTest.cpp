// Every committed fuzz input, in any build: the crash reproducers (regressions/) and the corpus
// the fuzzer grew (corpus/, seeds/) load with no exception but the documented ones and, in
// the sanitizer build, no sanitizer report (tests/fuzz/README.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "FuzzInputs.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path FUZZ_DIR = RISER_FUZZ_DIR;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `load` on every file of the target's directories; returns how many.
int replay(const std::string& target, const std::function<void(std::string_view)>& load) {
  int n = 0;
  for (const char* kind : {"regressions", "corpus", "seeds"}) {
    const fs::path dir = FUZZ_DIR / kind / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      EXPECT_NO_THROW(load(readFile(entry.path()))) << entry.path();
      ++n;
    }
  }
  return n;
}

}  // namespace

TEST(FuzzRegression, EveryConfigInputLoadsOrGivesAConfigError) {
  EXPECT_GT(replay("config", riser::fuzz::loadConfig), 0);
}

TEST(FuzzRegression, EveryUnitsInputParsesOrGivesInvalidArgument) {
  EXPECT_GT(replay("units", riser::fuzz::parseUnits), 0);
}

TEST(FuzzRegression, SetLinesFollowTheMarker) {
  const auto in = riser::fuzz::splitConfigInput("run: {seed: 2}\n#--set\nrun.seed=3\n\ngas.density=1\n");
  EXPECT_EQ(in.yaml, "run: {seed: 2}");
  EXPECT_EQ(in.overrides, (std::vector<std::string>{"run.seed=3", "gas.density=1"}));
  EXPECT_EQ(riser::fuzz::splitConfigInput("#--set\na=1").overrides, (std::vector<std::string>{"a=1"}));
  EXPECT_TRUE(riser::fuzz::splitConfigInput("a: 1\n").overrides.empty());
}
