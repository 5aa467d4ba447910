// Long verification (CTest labels dsmc;long): Haff's law at e = 0.8 and 0.95, the
// probability scheme on Haff, more parcels, and Haff in a 3D cube at e = 0.9 and 0.7.
#include <gtest/gtest.h>

#include <string>

#include "core/Config.hpp"
#include "dsmc/Verification.hpp"
#include "test_util.hpp"

namespace {

using riser::core::Config;
using riser::dsmc::verification::runVerification;

riser::dsmc::verification::VerificationResult run(const std::string& name,
                                                  std::initializer_list<const char*> sets) {
  Config cfg = Config::fromFile(std::string(RISER_SOURCE_DIR) + "/inputs/verification/" + name + ".yaml");
  for (const char* s : sets) cfg.set(s);
  const auto r = runVerification(name, cfg);
  std::printf("[%s] measured %.6g theory %.6g error %.3g (tol %.3g): %s\n", r.name.c_str(), r.measured,
              r.theory, r.error, r.tolerance, r.description.c_str());
  return r;
}

// Haff at e = 0.8 and 0.95 against the a2-corrected rate (van Noije & Ernst: a2 = -0.0126 and
// -0.0097, rate -0.24 % and -0.18 %). Tolerance 3 % as in the fast set (test_verification.cpp):
// over 10 seeds the worst of 20 times was at most 1.3 % and 1.2 %, per-time sd 0.5 % and 0.3 %.
TEST(HaffLong, E08) { EXPECT_TRUE(run("haff", {"particles.restitution=0.8"}).passed); }
TEST(HaffLong, E095) { EXPECT_TRUE(run("haff", {"particles.restitution=0.95"}).passed); }
TEST(HaffLong, ProbabilitySchemeE06) { EXPECT_TRUE(run("haff", {"collision.scheme=probability"}).passed); }
TEST(HaffLong, MoreParcelsE06) { EXPECT_TRUE(run("haff", {"box.parcels=80000", "run.seed=2"}).passed); }

// Haff in a 3D periodic cube (issue #19), e = 0.9 and 0.7, a2 = -0.0146 and +0.0013 (rate
// -0.27 % and +0.02 %), the same 3 % on the worst of 20 times to 10 tau0 as the slab cases.
TEST(HaffLong, Cube3dE09) { EXPECT_TRUE(run("haff_3d", {"particles.restitution=0.9"}).passed); }
TEST(HaffLong, Cube3dE07) { EXPECT_TRUE(run("haff_3d", {"particles.restitution=0.7"}).passed); }

// Simple shear (issue #19): the cube at e = 0.97 (gamma chosen for theta ~ 1e-4, as at 0.9),
// with blocks of 100 collisions since theta relaxes at zeta ~ 0.02 nu; and the one-layer slab
// (3D collisions of a monolayer: the same d = 3 theory) at e = 0.9. Tolerances as the fast case.
// The slab's side is ~220 mean free paths (the cube's 29), so its mean-flow fluctuations outlive
// the run (viscous time ~ (L/lambda)^2 collision times) and the blocks of its profile are not
// independent: only its theta is checked (docs/dsmc.md, "Simple shear").
TEST(SimpleShearLong, Cube3dE097) {
  const auto r = run("simple_shear_3d", {"particles.restitution=0.97", "box.shear_rate=1198 1/s",
                                         "verification.transient_collisions=300",
                                         "verification.block_collisions=100", "verification.blocks=12"});
  EXPECT_TRUE(r.passed) << r.description;
  EXPECT_LT(r.details.at("profile_worst_slip_in_se"), 5.0) << r.description;
}
TEST(SimpleShearLong, SlabE09) { EXPECT_TRUE(run("simple_shear", {}).passed); }

}  // namespace
