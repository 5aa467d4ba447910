// Verification of the particle phase against kinetic theory and exact settling, through the
// same library API `riser verify` calls (dsmc/Verification.hpp) and the inputs in
// inputs/verification/. Tolerances and their statistics are stated per test.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/Config.hpp"
#include "dsmc/PeriodicBox.hpp"
#include "dsmc/Verification.hpp"
#include "test_util.hpp"

namespace {

using riser::core::Config;
using riser::dsmc::verification::runVerification;
using riser::dsmc::verification::VerificationResult;

Config input(const std::string& name) {
  return Config::fromFile(std::string(RISER_SOURCE_DIR) + "/inputs/verification/" + name + ".yaml");
}

VerificationResult run(const std::string& name, std::initializer_list<const char*> sets = {}) {
  Config cfg = input(name);
  for (const char* s : sets) cfg.set(s);
  const VerificationResult r = runVerification(name, cfg);
  std::printf("[%s] measured %.6g theory %.6g error %.3g (tol %.3g): %s\n", r.name.c_str(), r.measured,
              r.theory, r.error, r.tolerance, r.description.c_str());
  cfg.checkAllKeysUsed();
  return r;
}

// 1. Collision frequency, eps_s = 0.001, 0.01, 0.05, g0 = 1: each run has 1e5 events
// (50000 parcels x 4 collisions / 2), Poisson relative error 1/sqrt(1e5) = 0.32 %, so the
// 2 % tolerance of the brief is > 6 sigma and any real bias above ~1 % shows.
class CollisionFrequency : public ::testing::TestWithParam<const char*> {};
TEST_P(CollisionFrequency, MatchesKineticTheoryWithoutEnskog) {
  const std::string set = std::string("box.solids_fraction=") + GetParam();
  const auto r = run("collision_frequency", {set.c_str()});
  EXPECT_TRUE(r.passed) << r.description;
  EXPECT_LT(r.error, 0.02);
}
TEST_P(CollisionFrequency, MatchesEnskogWithCarnahanStarling) {
  const std::string set = std::string("box.solids_fraction=") + GetParam();
  const auto r = run("collision_frequency", {set.c_str(), "collision.enskog=true"});
  EXPECT_TRUE(r.passed) << r.description;
}
TEST_P(CollisionFrequency, ProbabilitySchemeMatchesToo) {
  const std::string set = std::string("box.solids_fraction=") + GetParam();
  const auto r = run("collision_frequency", {set.c_str(), "collision.scheme=probability"});
  EXPECT_TRUE(r.passed) << r.description;
}
INSTANTIATE_TEST_SUITE_P(SolidsFractions, CollisionFrequency, ::testing::Values("0.001", "0.01", "0.05"));

// 1b. Collision frequency in a 3D periodic cube (issue #19): cubic sub-cells, 8 through the
// depth, Enskog with the Carnahan-Starling g0 at eps_s = 0.05 and 0.2 (g0 = 1.24 and 1.76).
// 1e5 events per run, Poisson sd 0.32 %: the 3 % of the issue is 9 sd, and what a 3D binning
// or the sub-cell volume could get wrong (a factor sz = 8 or the 2/3 of Eq. 13) is far outside.
// Measured -0.21 % / -0.19 % (seeds 7, 8) at 0.05 and +0.15 % / +0.14 % at 0.2.
class CollisionFrequency3d : public ::testing::TestWithParam<const char*> {};
TEST_P(CollisionFrequency3d, MatchesEnskogWithCarnahanStarlingInACube) {
  const std::string set = std::string("box.solids_fraction=") + GetParam();
  const auto r = run("collision_frequency_3d", {set.c_str()});
  EXPECT_TRUE(r.passed) << r.description;
  EXPECT_LT(r.error, 0.03);
}
INSTANTIATE_TEST_SUITE_P(SolidsFractions, CollisionFrequency3d, ::testing::Values("0.05", "0.2"));

// 9. Front and back walls of a slab 7.5 d deep: rebounds against the kinetic-theory wall flux
// n sqrt(theta_z/(2 pi)), within 4 Poisson sd of the expected 2e5 hits (0.9 %); a wall placed
// at the face instead of a radius in would be 1/7.5 = 13 % off, a non-Maxwellian w or a lost
// rebound shows too. Hits of one parcel are more regular than Poisson, so 4 sd is conservative.
TEST(FaceWallFlux, SlabWallsAreHitAtTheKineticTheoryFlux) {
  const auto r = run("face_wall_flux");
  EXPECT_TRUE(r.passed) << r.description;
  const auto deeper = run("face_wall_flux", {"box.depth=20um", "collision.subcells=[2, 2, 8]", "run.seed=14"});
  EXPECT_TRUE(deeper.passed) << deeper.description;
}

// 2. Haff's law over 10 tau0 with the homogeneous cooling state's rate (van Noije & Ernst
// 1998: tau = tau0/(1 + 3 a2/16), d = 3), e = 0.3, 0.4, 0.6 here (0.8, 0.95 in the long set).
// Tolerance 3 % on the worst of 20 times, from 10 seeds x 5 restitutions with 2e4 parcels:
// the per-time sd of theta/theta0 is 0.3-1.0 % (largest at small e), the worst of 20
// correlated times averaged 0.7-1.8 % and never exceeded 2.75 %; what is left systematic
// (+0.5 to +1.1 % at 10 tau0: the first Sonine a2 is 9 % above the measured one at e = 0.3,
// and a2 grows from the Maxwellian start) is inside. Without the a2 correction theta is 3-4 %
// below the theory at e = 0.3-0.4, and these fail.
class Haff : public ::testing::TestWithParam<const char*> {};
TEST_P(Haff, CoolingFollowsHaffsLawWithTheSonineCorrection) {
  const std::string set = std::string("particles.restitution=") + GetParam();
  const auto r = run("haff", {set.c_str()});
  EXPECT_TRUE(r.passed) << r.description;
}
INSTANTIATE_TEST_SUITE_P(Restitution, Haff, ::testing::Values("0.3", "0.4", "0.6"));

// 2b. Haff's law in a 3D periodic cube (issue #19) with sub-cells through the depth, e = 0.7
// here (0.9 and 0.7 again in the long set), the same 3 % on the worst of 20 times to 10 tau0.
// Measured worst 0.7 % and 1.2 % (seeds 11, 12); e = 0.9: 0.8 % and 0.5 %.
TEST(Haff3d, CoolingInACubeFollowsHaffsLawWithTheSonineCorrection) {
  const auto r = run("haff_3d", {"particles.restitution=0.7"});
  EXPECT_TRUE(r.passed) << r.description;
}

// The non-Gaussianity that sets the correction: the DSMC's fourth cumulant after 2 tau0 at
// e = 0.3 against van Noije & Ernst's 3D a2 = 0.118. Over 10 seeds it measured 0.108
// (sd 0.006 per run): the first Sonine approximation overestimates a2 at strong dissipation
// (Brilliantov & Poeschel 2006, EPL 74:424). 0.03 = 3 sd + that 0.01; the 2D value (d = 2,
// 0.179) or a Maxwellian (0) are ruled out.
TEST(HaffSonine, FourthCumulantIsThatOfThe3dCoolingState) {
  const auto r = run("haff", {"particles.restitution=0.3"});
  EXPECT_NEAR(r.details.at("a2_measured"), r.details.at("a2_theory"), 0.03) << r.description;
  EXPECT_NEAR(r.details.at("a2_theory"), riser::dsmc::sonineA2(0.3, 3), 1e-15);
}

// The d-dimensional first Sonine a2 (van Noije & Ernst 1998): zero for elastic spheres and
// at e = 1/sqrt(2), where 1 - 2 e^2 changes sign; at d = 3 it is their 3D form
// 16 (1 - e)(1 - 2 e^2)/(81 - 17 e + 30 e^2 (1 - e)).
TEST(HaffSonine, FirstSonineCoefficientAndCoolingFactor) {
  using riser::dsmc::sonineA2;
  EXPECT_EQ(sonineA2(1.0, 3), 0.0);
  EXPECT_NEAR(sonineA2(1.0 / std::sqrt(2.0), 3), 0.0, 1e-16);
  for (const double e : {0.3, 0.4, 0.6, 0.8, 0.95}) {
    const double three_d =
        16.0 * (1.0 - e) * (1.0 - 2.0 * e * e) / (81.0 - 17.0 * e + 30.0 * e * e * (1.0 - e));
    EXPECT_NEAR(sonineA2(e, 3), three_d, 1e-15) << e;
  }
  EXPECT_NEAR(riser::dsmc::sonineCoolingFactor(sonineA2(0.4, 3)), 1.0 + 3.0 * 0.084691 / 16.0, 1e-6);
}

// 10. Simple shear in a 3D periodic cube (issue #19), e = 0.9, phi = 0.05, Enskog rate: the
// steady theta/(gamma d)^2 of the peculiar velocities against the Grad solution of the
// Boltzmann USF with the rate times chi (docs/dsmc.md, "Simple shear"); tolerance = 4 block
// standard errors + the Grad solution's accuracy (1.6 % Sonine truncation + the measured
// |P_zz - P_yy|/p, derived there). Here 1e4 parcels and 60 collisions of transient (the start is
// at the steady theta within 3 %, and theta relaxes in 1/zeta ~ 16 collision times), ~4 s of CPU;
// measured -2.5 % (se 0.34 %) against a tolerance of 5.0 %; the input's 2e4 parcels: -2.7 %.
// The mean profile: every y bin's <u - gamma (y - L_y/2)> within 5 of its block standard errors
// (t with 9 degrees of freedom: P(|t| > 5) ~ 1e-3 per bin); measured worst 1.2.
// The collisional transfer of a point-collision DSMC vanishes but for re-collisions of a pair
// (a fraction ~1/n of the events for n parcels per sub-cell, each carrying dp over ~ a mean free
// path, so of order p/n): |P_xy^c|/p < 4 se + 1/n; measured -0.0045 +- 0.0013 with 1/n = 0.0027.
TEST(SimpleShear, SteadyTemperatureInACubeAtE09) {
  const auto r = run("simple_shear_3d", {"box.parcels=10000", "verification.transient_collisions=60"});
  EXPECT_TRUE(r.passed) << r.description;
  EXPECT_LT(r.details.at("profile_worst_slip_in_se"), 5.0) << r.description;
  EXPECT_LT(std::abs(r.details.at("pxy_collisional_over_p")),
            4.0 * r.details.at("pxy_collisional_over_p_se") + 1.0 / r.details.at("parcels_per_subcell"));
  // The shear stress against Grad's with the same stated accuracy (measured -0.3350 vs -0.3311).
  EXPECT_NEAR(r.details.at("pxy_kinetic_over_p"), r.details.at("pxy_grad_over_p"),
              4.0 * r.details.at("pxy_kinetic_over_p_se") +
                  r.details.at("theory_accuracy") * std::abs(r.details.at("pxy_grad_over_p")));
}

// 3. Maxwellian: 2e5 parcels, kurtosis standard error sqrt(24/N) = 0.011 per component, so
// +-0.05 is 4.5 sigma; the start is uniform (kurtosis 1.8), so passing needs real relaxation.
TEST(Maxwellian, UniformStartRelaxesToGaussianKurtosis) {
  const auto r = run("maxwellian");
  EXPECT_TRUE(r.passed) << r.description;
  EXPECT_NEAR(r.measured, 3.0, 0.05);
}

// 5. Terminal velocity for every drag law except none, 100 um (Re ~ 1-10): 60 relaxation
// times leave e^-60 of the initial deficit, so the only error is the integrator's; 0.5 %.
class Terminal : public ::testing::TestWithParam<const char*> {};
TEST_P(Terminal, ReachesTheDragLawsTerminalVelocity) {
  const std::string set = std::string("particles.drag.model=") + GetParam();
  const auto r = run("terminal_velocity", {set.c_str()});
  EXPECT_TRUE(r.passed) << r.description;
}
INSTANTIATE_TEST_SUITE_P(Laws, Terminal, ::testing::Values("di_felice", "beetstra", "wen_yu", "stokes"));

// 5b. Stokes' law at Re = 5e-6 within 5 % (di_felice's own limit is 0.96 Stokes).
class StokesSettling : public ::testing::TestWithParam<const char*> {};
TEST_P(StokesSettling, BaseCaseParticleSettlesAtStokesVelocity) {
  const std::string set = std::string("particles.drag.model=") + GetParam();
  const auto r = run("stokes_settling", {set.c_str()});
  EXPECT_TRUE(r.passed) << r.description;
}
INSTANTIATE_TEST_SUITE_P(Laws, StokesSettling,
                         ::testing::Values("di_felice", "beetstra", "wen_yu", "stokes"));

// 4. Numerical parameters: halving the particle step or doubling the sub-cells leaves the
// collision frequency unchanged within error. Each run has 1e5 events (sd 0.32 %); the
// difference of two independent runs has sd 0.45 %, so 4 sd = 1.8 %.
TEST(ParameterIndependence, CollisionFrequencyUnchangedByStepAndSubcells) {
  const auto base = run("collision_frequency", {"box.solids_fraction=0.05"});
  const auto half_step = run("collision_frequency",
                             {"box.solids_fraction=0.05", "box.collision_time_fraction=0.01", "run.seed=8"});
  const auto fine_cells =
      run("collision_frequency", {"box.solids_fraction=0.05", "collision.subcells=[4, 4]", "run.seed=9"});
  const double sd = std::sqrt(2.0) * 1.0 / std::sqrt(1e5);
  EXPECT_NEAR(half_step.measured / base.measured, 1.0, 4.0 * sd);
  EXPECT_NEAR(fine_cells.measured / base.measured, 1.0, 4.0 * sd);
}

// 8. Agglomerating fraction of first-step collisions with iwadate_horio vs
// 1 - exp(-v_cr^2/(4 theta)) at v_cr/sqrt(theta) = 1 and 0.5, within 0.01 absolute: 1e5
// events give a binomial sd of 0.0013 (0.001 at the smaller fraction), so 0.01 is > 7 sd;
// the O(nu dt) in-step excess at dt = 0.01/nu is below 0.002 (docs/dsmc.md).
TEST(AgglomerationFraction, MatchesTheCollisionWeightedMaxwellian) {
  const auto r = run("agglomeration_fraction");
  EXPECT_TRUE(r.passed) << r.description;
  // theta = 4 v_cr^2 gives v_cr / sqrt(theta) = 0.5.
  const auto r2 = run("agglomeration_fraction", {"box.granular_temperature=1.0857e-2"});
  EXPECT_TRUE(r2.passed) << r2.description;
  EXPECT_NEAR(r2.theory, 1.0 - std::exp(-0.0625), 1e-3);
}

// The registry and inputs/verification/ agree: every case has its input file, with a
// verification: section, and every file there is a registered case, so `riser verify` runs
// each by name (the tests above run every one with its input).
TEST(VerificationApi, EveryCaseHasItsInputAndEveryInputIsACase) {
  const auto& cases = riser::dsmc::verification::verificationCases();
  for (const std::string& name : cases.names()) EXPECT_TRUE(input(name).root().has("verification")) << name;
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(RISER_SOURCE_DIR) + "/inputs/verification")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_TRUE(cases.contains(entry.path().stem().string())) << entry.path();
    ++files;
  }
  EXPECT_EQ(files, static_cast<int>(cases.names().size()));
}

TEST(VerificationApi, UnknownNameIsAnError) {
  Config cfg = input("haff");
  EXPECT_THROW(runVerification("no_such_case", cfg), riser::core::ConfigError);
}

}  // namespace
