// Long verification (CTest labels dsmc;long): Haff's law at e = 0.8 and 0.95, the
// probability scheme on Haff, and the coupled gas-particle periodic box.
#include <gtest/gtest.h>

#include <string>

#include "core/Config.hpp"
#include "dsmc/Verification.hpp"
#include "test_util.hpp"

namespace {

using riser::core::Config;
using riser::dsmc::verification::runVerification;

riser::dsmc::verification::VerificationResult run(const std::string& name, std::initializer_list<const char*> sets) {
  Config cfg = Config::fromFile(std::string(RISER_SOURCE_DIR) + "/inputs/verification/" + name + ".yaml");
  for (const char* s : sets) cfg.set(s);
  const auto r = runVerification(name, cfg);
  std::printf("[%s] measured %.6g theory %.6g error %.3g (tol %.3g): %s\n", r.name.c_str(), r.measured, r.theory,
              r.error, r.tolerance, r.description.c_str());
  return r;
}

// Haff at e = 0.8 and 0.95 (tolerance 3 %: Sonine a2 = 0.009 and 0.0015 change the rate by
// < 0.2 %; sampling sd 0.6 % per time with 2e4 parcels).
TEST(HaffLong, E08) { EXPECT_TRUE(run("haff", {"particles.restitution=0.8"}).passed); }
TEST(HaffLong, E095) { EXPECT_TRUE(run("haff", {"particles.restitution=0.95"}).passed); }
TEST(HaffLong, ProbabilitySchemeE06) { EXPECT_TRUE(run("haff", {"collision.scheme=probability"}).passed); }
TEST(HaffLong, MoreParcelsE06) { EXPECT_TRUE(run("haff", {"box.parcels=80000", "run.seed=2"}).passed); }

}  // namespace
