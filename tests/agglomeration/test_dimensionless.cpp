// seed 004 Eqs. (3)-(4), (11)-(21) and seed 002 Eq. (21).
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "agglomeration/DimensionlessGroups.hpp"
#include "agglomeration/EnergyCriterion.hpp"
#include "agglomeration/VanDerWaals.hpp"

using namespace riser::agglomeration;

TEST(DimensionlessGroups, SystemFormsByHand) {
  const CohesionStrength c{2e-8, 0.3};
  EXPECT_DOUBLE_EQ(riserBondNumber(c, {1.2, 0.05, 1e-6}), 2e-8 / (1.2 * 0.0025 * 1e-12));
  EXPECT_DOUBLE_EQ(riserAgglomerateNumber(c, {1.2, 0.05, 1e-6}), 0.09 / (3 * 0.0025));
  EXPECT_DOUBLE_EQ(shearBondNumber(c, {2500, 100, 1e-5}), 2e-8 / (2500 * 1e4 * 1e-20));
  EXPECT_DOUBLE_EQ(shearAgglomerateNumber(c, {2500, 100, 1e-5}), 0.09 / (3 * 1e4 * 1e-10));
  EXPECT_DOUBLE_EQ(coolingAgglomerateNumber(c, {2500, 0.01, 1e-5, 2.0}), 0.09 / (3 * 0.01 / 4));
  EXPECT_DOUBLE_EQ(coolingBondNumber(c, {2500, 0.01, 1e-5, 2.0}), 2e-8 / (0.01 * 2500 * 1e-10 / 4));
  EXPECT_DOUBLE_EQ(gravityBondNumber(c, {1e-12, 1e-5, 9.81}), 2e-8 / (1e-12 * 9.81));
  EXPECT_DOUBLE_EQ(gravityAgglomerateNumber(c, {1e-12, 1e-5, 9.81}), 0.09 / (3 * 1e-5 * 9.81));
  EXPECT_DOUBLE_EQ(agglomerateNumber(0.3, 0.03), 1.0);
}

TEST(DimensionlessGroups, VanDerWaalsBondAndAgglomerateNumbersAreProportional) {
  // seed 004 Sec. 4.4, Eqs. (22)-(23): for vdW, F_max and m v_crit^2 are both proportional to
  // A, so Ag/Bo_G does not depend on A.
  const double d = 1e-6, e = 0.6, mu = 1600 * riser::core::PI * 1e-18 / 6 / 2;
  const RiserSystem riser{1.2, 5e-5, d};
  double ratio0 = 0;
  for (double a : {1e-20, 1e-19, 1e-18}) {
    VanDerWaalsParams p;
    p.hamaker = a;
    const VanDerWaals law(p);
    const auto g = PairGeometry::equalSpheres(d);
    const double v = std::sqrt(energyCriticalVelocitySquared(cohesiveEnergy(law, g), e, mu));
    const CohesionStrength c{law.maxForce(g), v};
    const double ratio = riserAgglomerateNumber(c, riser) / riserBondNumber(c, riser);
    if (ratio0 == 0) ratio0 = ratio;
    EXPECT_NEAR(ratio / ratio0, 1.0, 1e-9);
  }
}

TEST(StokesNumber, ScalesAsDiameterSquaredLikeSeed002Table2) {
  // seed 002 Table 2: St = 0.14, 0.87, 3.49, 13.97 at d = 2, 5, 10, 20 um. The flow inputs
  // (U, D, mu) are not all given, so test the d^2 law against the table's ratios; the
  // tolerance is the rounding of the tabulated values: a ratio X/3.49 of two numbers rounded
  // to +-0.005 is uncertain by (X/3.49) (0.005/X + 0.005/3.49).
  const StokesInputs base{2500, 9.0, 10e-6, 2e-3, 1.8e-5};
  const double st10 = stokesNumber(base);
  auto at = [&](double d) { StokesInputs s = base; s.diameter = d; return stokesNumber(s) / st10; };
  for (const auto& [d, x] : {std::pair{20e-6, 13.97}, std::pair{5e-6, 0.87}, std::pair{2e-6, 0.14}})
    EXPECT_NEAR(at(d), x / 3.49, x / 3.49 * (0.005 / x + 0.005 / 3.49)) << d;
  // With U = 9 m/s (seed 002 inlet), rho_p = 2500, mu = 1.8e-5 and D = 2 mm, St(10 um) = 3.47.
  EXPECT_NEAR(st10, 2500 * 9.0 * 1e-10 / (18 * 2e-3 * 1.8e-5), 1e-12);
}
