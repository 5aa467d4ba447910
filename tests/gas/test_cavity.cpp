// Lid-driven cavity at Re = 100 on 129 x 129 cells against Ghia, Ghia & Shin (1982).
#include <gtest/gtest.h>

#include <cstdlib>

#include "Cavity.hpp"

namespace riser::gas {
namespace {

using namespace test;

// Tolerance 0.02 U_lid (the requirement). Ghia's multigrid solution on 129² nodes is itself
// second-order accurate with a few 1e-3 U discretisation error at Re = 100, and ours on 129²
// cells carries an error of the same order, so ~5e-3 is expected (measured 0.005 and 0.009).
// At Re = 100 the cell Reynolds number is 0.78: even first-order upwind stays inside 0.02
// (0.0053 / 0.0071), so this test checks the viscous, pressure, lid and wall treatment and
// the SIMPLEC steady state, not the convection order (the Taylor–Green test does that).
TEST(GasCavity, Re100CentrelinesMatchGhia) {
  const CavityResult r = runCavity(100, 129, Convection::VanLeer, 0.02, 5000);
  ASSERT_LT(r.steps, 5000);
  const Profile gu = readGhia(RISER_TEST_DATA "/ghia1982_u_vertical_centreline.csv", 100);
  const Profile gv = readGhia(RISER_TEST_DATA "/ghia1982_v_horizontal_centreline.csv", 100);
  const double du = maxDeviation(r.u_vertical, gu), dv = maxDeviation(r.v_horizontal, gv);
  std::printf("cavity Re=100 129^2: max |u - Ghia| = %.4f, max |v - Ghia| = %.4f, %d steps, %.1f s\n", du, dv,
              r.steps, r.seconds);
  EXPECT_LE(du, 0.02);
  EXPECT_LE(dv, 0.02);
  if (const char* dir = std::getenv("RISER_GAS_CSV_DIR")) writeProfiles(std::string(dir) + "/gas_cavity_re100.csv", r);
}

}  // namespace
}  // namespace riser::gas
