// Steady simple shear of the DEM cube against kinetic theory and against the DSMC box
// (issue #19; theory and tolerance in shear_box.hpp, docs/dem.md "Simple shear").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/Config.hpp"
#include "dsmc/Verification.hpp"
#include "shear_box.hpp"

namespace riser::dem::test {
namespace {

struct ShearResult {
  double measured = 0.0, theory = 0.0, tolerance = 0.0;  ///< theta/(gamma d)^2
  double se = 0.0;                                        ///< relative standard error of theta
  double e_int = 0.0;                                     ///< the integrated restitution of the contact
  double worst_slip = 0.0;                                ///< largest |<u - u_x(y)>| / se over the y bins
  double share_theory = 0.0;                              ///< Enskog's P_xy^c / P_xy^k
  double grad = 0.0;                                      ///< the Grad (Boltzmann, rate x chi) theta/(gamma d)^2
  DemShearMeasurement m;
};

// n_side^3 spheres, 30 steps per contact, t_c = contact_fraction / nu0; `transient`
// collisions per particle (theta took ~60 at e = 0.9 to reach its plateau from the Grad
// value), then 8 blocks of `block` (long against theta's correlation time, shear_box.hpp). The contacts must be stiff in the measure that matters for a
// gas, the distance sqrt(theta) t_c travelled during a contact against d (docs/dem.md, "Simple
// shear"): 0.013 d for t_c nu0 = 0.01 at phi = 0.05, so t_c nu0 = 0.002 at phi = 0.01.
ShearResult shearCube(double e, double phi, double transient, double block, double contact_fraction, int n_side) {
  Box3d b{.n_side = n_side, .phi = phi, .e = e, .contact_fraction = contact_fraction};
  const double e_int = phaseAveragedRestitution(b);  // what the gas's contacts return (cube_box.hpp)
  b.shear_rate = shearRateFor(e_int, phi);
  auto dem = makeShearedCube(b);
  ShearResult r;
  r.e_int = e_int;
  r.m = measureDemShear(*dem, transient, block, 8);
  const double chi = dsmc::carnahanStarling(phi), scale = b.shear_rate * b.shear_rate * D3 * D3;
  const dsmc::UniformShear grad = dsmc::gradUniformShear(e_int, phi, chi);
  const dsmc::UniformShear ns = dsmc::navierStokesUniformShear(e_int, phi, chi);
  const double transfer = enskogTransferFactor(e_int, phi, chi);
  r.measured = r.m.theta / scale;
  r.theory = grad.theta * transfer;  // (SB1)
  r.share_theory = enskogCollisionalShare(e_int, phi, chi);
  r.grad = grad.theta;
  r.se = r.m.theta_se / r.m.theta;
  // 4 se + Sonine 1.6 % + |P_zz - P_yy|/p + the transfer factor's Navier-Stokes error.
  r.tolerance = 4.0 * r.se + 0.016 + std::abs(r.m.p_zz - r.m.p_yy) / r.m.pressure +
                std::abs(transfer - 1.0) * std::abs(ns.theta / grad.theta - 1.0);
  for (std::size_t j = 0; j < r.m.bin_slip.size(); ++j)
    r.worst_slip = std::max(r.worst_slip, std::abs(r.m.bin_slip[j]) / r.m.bin_slip_se[j]);
  std::printf("[dem shear] e = %.4f (integrated %.4f), phi = %.3g: theta/(gamma d)^2 = %.4g +- %.2f%%, theory %.4g "
              "(Grad %.4g x transfer %.4f), ratio %.4f, tolerance %.2f%%; P_xy/p kinetic %.4f +- %.4f, collisional "
              "%.4f +- %.4f (Grad kinetic %.4f; Enskog collisional/kinetic %.4f); P_zz - P_yy = %.3f p; profile worst %.2f se\n",
              e, e_int, phi, r.measured, 100.0 * r.se, r.theory, grad.theta, transfer, r.measured / r.theory,
              100.0 * r.tolerance, r.m.p_xy_kinetic / r.m.pressure, r.m.p_xy_kinetic_se / r.m.pressure,
              r.m.p_xy_collisional / r.m.pressure, r.m.p_xy_collisional_se / r.m.pressure, grad.p_xy, r.share_theory,
              (r.m.p_zz - r.m.p_yy) / r.m.pressure, r.worst_slip);
  return r;
}

void expectTheory(const ShearResult& r) {
  EXPECT_NEAR(r.measured / r.theory, 1.0, r.tolerance);
  // The mean profile: each y bin's <u - gamma (y - L_y/2)> within 5 block standard errors
  // (t with 9 degrees of freedom: P(|t| > 5) ~ 1e-3 per bin).
  EXPECT_LT(r.worst_slip, 5.0);
  // Collisional transfer is real in the DEM: the contact part of P_xy over the kinetic part
  // against Enskog's eta_c/eta_k (shear_box.hpp), within the Navier-Stokes order's 13 % and
  // 4 standard errors of the ratio (both parts' block errors, added in quadrature).
  const double share = r.m.p_xy_collisional / r.m.p_xy_kinetic;
  const double share_se = std::abs(share) * std::hypot(r.m.p_xy_collisional_se / r.m.p_xy_collisional,
                                                       r.m.p_xy_kinetic_se / r.m.p_xy_kinetic);
  EXPECT_LT(r.m.p_xy_kinetic, 0.0);
  EXPECT_NEAR(share, r.share_theory, 0.13 * r.share_theory + 4.0 * share_se);
  // For scripts/dem_shear.py (docs/figures/dem_shear.png), from --gtest_output=xml.
  auto record = [](const char* key, double value) { ::testing::Test::RecordProperty(key, std::to_string(value)); };
  record("e_integrated", r.e_int);
  record("theta_reduced", r.measured);
  record("theta_se_relative", r.se);
  record("theta_theory", r.theory);
  record("theta_grad", r.grad);
  record("tolerance", r.tolerance);
  record("collisional_share", share);
  record("collisional_share_theory", r.share_theory);
  for (std::size_t j = 0; j < r.m.bin_slip.size(); ++j) {
    const double scale = std::sqrt(r.m.theta);  // the slip in units of the thermal speed
    record(("slip_" + std::to_string(j)).c_str(), r.m.bin_slip[j] / scale);
    record(("slip_se_" + std::to_string(j)).c_str(), r.m.bin_slip_se[j] / scale);
  }
}

TEST(DemShearLong, CubeE09Phi005AgainstEnskog) { expectTheory(shearCube(0.9, 0.05, 80.0, 30.0, 0.01, 12)); }

// At e = 0.97 theta relaxes 3 x slower (zeta* ~ 1 - e^2): 180 collisions of transient; and
// theta ~ 1/(1 - e^2) magnifies a contact's error in e 33-fold, so contacts 4 x stiffer
// (t_c nu0 = 0.01 measured +5.9 %, outside the tolerance of 4.6 %); 1000 spheres.
TEST(DemShearLong, CubeE097Phi005AgainstEnskog) { expectTheory(shearCube(0.97, 0.05, 180.0, 40.0, 0.0025, 10)); }

// The two collision paths at phi = 0.01 (1000 spheres; t_c nu0 = 0.01 there measured +13.6 %
// against the theory: contacts 5 x softer in sqrt(theta) t_c / d), where collisional transfer
// (which the point-collision DSMC lacks, docs/dsmc.md) raises the DEM's theta by R_NS - 1 =
// 3 %: the DSMC cube (inputs/verification/simple_shear_3d.yaml at the DEM's restitution and
// phi, 1e4 parcels) and the DEM differ by R_NS within both standard errors (4 sigma) and the
// transfer factor's Navier-Stokes error. (The "within 5 %" is recorded, not asserted:
// R_NS alone takes 3 % of it, the statistics ~2 %.)
TEST(DemShearLong, DemAndDsmcAgreeAtPhi001) {
  const ShearResult dem = shearCube(0.9, 0.01, 100.0, 30.0, 0.002, 10);
  expectTheory(dem);
  core::Config cfg = core::Config::fromFile(std::string(RISER_SOURCE_DIR) + "/inputs/verification/simple_shear_3d.yaml");
  // The input's d = 1 um and start theta = 1e-4 m^2/s^2: the gamma of the same theory at that scale.
  const double gamma = shearRateFor(dem.e_int, 0.01) * D3 / 1.0e-6 * std::sqrt(1.0e-4 / THETA3);
  for (const std::string& s : {"particles.restitution=" + std::to_string(dem.e_int), std::string("box.solids_fraction=0.01"),
                               std::string("box.parcels=10000"), "box.shear_rate=" + std::to_string(gamma) + " 1/s"})
    cfg.set(s);
  const auto dsmc_result = dsmc::verification::runVerification("simple_shear_3d", cfg);
  std::printf("[dsmc shear] %s\n", dsmc_result.description.c_str());
  const double ratio = dem.measured / dsmc_result.measured;
  const double dsmc_se = dsmc_result.details.at("theta_se_relative");
  const double chi = dsmc::carnahanStarling(0.01);
  const double transfer = enskogTransferFactor(dem.e_int, 0.01, chi);
  const double ns_error = std::abs(dsmc::navierStokesUniformShear(dem.e_int, 0.01, chi).theta /
                                   dsmc::gradUniformShear(dem.e_int, 0.01, chi).theta - 1.0);
  RecordProperty("dem_over_dsmc", std::to_string(ratio));
  RecordProperty("dsmc_theta_reduced", std::to_string(dsmc_result.measured));
  RecordProperty("dsmc_theta_se_relative", std::to_string(dsmc_se));
  EXPECT_NEAR(ratio / transfer, 1.0, 4.0 * std::hypot(dem.se, dsmc_se) + (transfer - 1.0) * ns_error);
}

}  // namespace
}  // namespace riser::dem::test
