// The same dilute periodic box with DEM and with DSMC (g0 from Carnahan-Starling): collision
// frequencies agree within 3% after the 2D/3D dimensional correction (dem_vs_dsmc.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "dem_vs_dsmc.hpp"

namespace riser::dem::test {

TEST(DemVsDsmc, CollisionFrequenciesAgreeAfterTheDimensionalCorrection) {
  // phi = 0.05 (eps_s = 0.0333). DEM: N = 1024 over 25 mean free times, ~1.3e4 collisions,
  // sampling error 0.9%, soft-contact shift O(t_c nu) = 1%. DSMC: 1e5 events, 0.3%, plus
  // its sub-cell and step bias (docs/dsmc.md, < 1%). Sum of the 1-sigma sampling errors and
  // the biases: ~3%, the tolerance.
  const double phi = 0.05;
  const double dem = elasticFrequencyRatio(32, phi, 7, 25.0);
  const auto dsmc = dsmcFrequency(phi, 7);
  const double dsmc_ratio = dsmc.measured / dsmc.theory;
  EXPECT_NEAR(dem, 1.0, 0.03);
  EXPECT_NEAR(dsmc_ratio, 1.0, 0.03);
  // DEM frequency x (nu_3D / nu_2D) against the DSMC frequency, both at the DSMC theta.
  EXPECT_NEAR(dem / dsmc_ratio, 1.0, 0.03);
  EXPECT_NEAR(dimensionalCorrection(phi), 2.0 * 1.088606 / 1.083795, 1e-6);  // g0_CS(1/30), g0_H(0.05)
  RecordProperty("dem_ratio", std::to_string(dem));
  RecordProperty("dsmc_ratio", std::to_string(dsmc_ratio));
}

}  // namespace riser::dem::test
