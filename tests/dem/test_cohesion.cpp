// Cohesive two-particle collisions (square-force law, seed 004 Eq. 10): the critical
// sticking velocity from bisection on the impact speed against the energy balance of seed
// 004 Eq. (2); contact counting and agglomerates as connected components.

#include <gtest/gtest.h>

#include <cmath>

#include "agglomeration/EnergyCriterion.hpp"
#include "agglomeration/SquareForce.hpp"
#include "dem_test_util.hpp"

namespace riser::dem {
namespace {
using test::DIAMETER;

// Square well: F_max = 5.12e-6 N up to x_max = 1e-4 m, W = F_max x_max = 5.12e-10 J.
// The cohesive force also acts during the contact and shifts the oscillator's equilibrium by
// F_max/k; relative to the contact amplitude v_1 sqrt(m*/k) (v_1 = impact speed at contact)
// that is eps = F_max / (v_1 sqrt(m* k)) = 2e-3 at v_crit for e = 0.5, so the soft contact
// departs from the hard-sphere balance of Eq. (2) by O(zeta eps (1 + 1/e)) ~ 1e-3 in e, i.e.
// ~1e-3 in v_crit (d ln v_crit / d ln e = -1/(1 - e^2)). The well edge is crossed within one
// step: energy error F v dt per crossing = (v dt / x_max) W ~ 1e-3 W. Bisection to 1e-4.
// The linear dashpot's force jumps to c v at contact onset, so velocity Verlet has an O(dt)
// error in e of up to ~2 zeta omega dt (docs/dem.md: -1.5% at e = 0.5 with 50 steps per
// contact, -0.4% with 200); with 200 steps that is < 0.5% in v_crit.
// Total expected deviation < 1%: tolerance 2% as required.
constexpr double F_MAX = 5.12e-6, X_MAX = 1.0e-4, STEPS = 200.0;

/// True if two particles approaching at relative speed v0 from the edge of the well stick.
bool sticks(double v0, double e) {
  const double side = 40.0 * DIAMETER;
  DemStepSetup s = test::periodicSetup(side, test::linearLaw(e, 0.0), STEPS);
  const agglomeration::SquareForce law({F_MAX, X_MAX});
  s.cohesion = &law;
  DemStep dem(std::move(s));
  const double gap = X_MAX * 1.001;
  dem.add({{.x = 0.5 * side - 0.5 * (DIAMETER + gap), .y = 0.5 * side, .u = 0.5 * v0, .diameter = DIAMETER,
            .density = test::DENSITY}});
  dem.add({{.x = 0.5 * side + 0.5 * (DIAMETER + gap), .y = 0.5 * side, .u = -0.5 * v0, .diameter = DIAMETER,
            .density = test::DENSITY}});
  // Climbing out of the well at the lowest speed takes at most sqrt(2 x_max m* / F_max) = 4 ms.
  const double t_end = 3.0 * X_MAX / v0 + 0.02;
  bool touched = false;
  while (dem.time() < t_end) {
    dem.step(dem.timeStep());
    touched = touched || dem.touchingContacts() > 0;
    if (touched && -test::overlapAlongX(dem) > X_MAX) return false;  // escaped the well
  }
  EXPECT_TRUE(touched);
  return true;
}

double bisectCriticalVelocity(double e, double v_guess) {
  const double v = test::stickingVelocity([e](double u) { return sticks(u, e); }, v_guess, 1e-4);
  EXPECT_FALSE(std::isnan(v)) << "[0.3, 3] v_guess does not bracket the critical velocity";
  return v;
}

class CriticalVelocity : public ::testing::TestWithParam<double> {};

TEST_P(CriticalVelocity, MatchesSeed004EnergyBalance) {
  const double e = GetParam();
  const double m_eff = 0.5 * test::particleMass();
  // seed 004 Eq. (2): v_crit^2 = 2 W (1 - e^2) / (m* e^2), W = F_max x_max (Eq. 10).
  const double expected = std::sqrt(agglomeration::energyCriticalVelocitySquared(F_MAX * X_MAX, e, m_eff));
  const double measured = bisectCriticalVelocity(e, expected);
  EXPECT_NEAR(measured, expected, 0.02 * expected);
  RecordProperty("vcrit_ratio", std::to_string(measured / expected));
}

INSTANTIATE_TEST_SUITE_P(Restitutions, CriticalVelocity, ::testing::Values(0.5, 0.9));

TEST(Counting, OneCollisionPerNewContactAndAgglomeratesAreComponents) {
  // Three particles in a row, each pair approaching slowly inside a strong well: two
  // collisions are counted (one per new contact, not per step in contact), contacts in
  // progress accumulate per step, and the three end as one agglomerate; a fourth far away
  // stays a singlet.
  const double side = 40.0 * DIAMETER;
  DemStepSetup s = test::periodicSetup(side, test::linearLaw(0.5, 0.0), 50.0);
  const agglomeration::SquareForce law({1e-3, X_MAX});
  s.cohesion = &law;
  DemStep dem(std::move(s));
  const double y = 0.5 * side, pitch = DIAMETER + 0.5 * X_MAX;
  for (int k = -1; k <= 1; ++k)
    dem.add({{.x = 0.5 * side + k * pitch, .y = y, .diameter = DIAMETER, .density = test::DENSITY}});
  dem.add({{.x = 0.1 * side, .y = 0.1 * side, .diameter = DIAMETER, .density = test::DENSITY}});
  const Eigen::Vector3d p0 = dem.momentum();
  for (int n = 0; n < 20000; ++n) dem.step(dem.timeStep());
  const Agglomerates a = dem.agglomerates();
  EXPECT_EQ(a.multiplets(), 1u);
  EXPECT_EQ(a.size.size(), 2u);
  EXPECT_EQ(a.label[0], a.label[2]);
  EXPECT_NE(a.label[0], a.label[3]);
  EXPECT_EQ(dem.touchingContacts(), 2u);
  // The stuck pairs bounce inside the well with e = 0.5 before settling: at least 2 collisions.
  EXPECT_GE(dem.counters().total_collisions, 2u);
  // Issue #18 item 6: each pair bonds at its first touch (it started within reach, but had
  // not touched); its bounces inside the well are re-collisions of a bonded pair.
  EXPECT_EQ(dem.counters().total_new_bonds, 2u);
  EXPECT_EQ(dem.counters().total_bonded_recollisions, dem.counters().total_collisions - 2);
  RecordProperty("collisions", std::to_string(dem.counters().total_collisions));
  EXPECT_GT(dem.counters().total_contact_steps, 1000u);
  std::uint64_t per_cell = 0;
  for (auto c : dem.counters().collisions) per_cell += c;
  EXPECT_EQ(per_cell, dem.counters().total_collisions);
  // Internal forces only: momentum conserved to round-off.
  EXPECT_NEAR((dem.momentum() - p0).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace riser::dem

namespace riser::dem {
namespace {

TEST(OpenSides, FallingParticleLeavesThroughTheInletAndIsBalanced) {
  // Walls left/right, inlet bottom, outlet top, gravity: a particle released at rest falls
  // y0 in sqrt(2 y0 / g) and is removed; the balance records it.
  DemStepSetup s = test::periodicSetup(40 * DIAMETER, test::linearLaw(0.9), 50.0);
  s.sides = core::Boundaries{};  // all walls, then the riser's open ends
  s.sides.bottom.kind = core::BoundaryKind::Inlet;
  s.sides.top.kind = core::BoundaryKind::Outlet;
  s.gravity = {0.0, -9.80665};
  DemStep dem(std::move(s));
  const double y0 = 10 * DIAMETER;
  dem.add({{.x = 20 * DIAMETER, .y = y0, .diameter = DIAMETER, .density = test::DENSITY}});
  const double t_fall = std::sqrt(2.0 * y0 / 9.80665);
  while (dem.parcels().size() > 0 && dem.time() < 2.0 * t_fall) dem.step(dem.timeStep());
  EXPECT_EQ(dem.parcels().size(), 0u);
  // Removed in the step the centre crosses y = 0: within one step of the free-fall time.
  EXPECT_NEAR(dem.time(), t_fall, 1.01 * dem.timeStep());
  EXPECT_EQ(dem.balance().exited_bottom, 1u);
  EXPECT_EQ(dem.balance().expectedResident(), 0u);
  EXPECT_NEAR(dem.balance().mass_out, test::particleMass(), 1e-12 * test::particleMass());
}

}  // namespace
}  // namespace riser::dem
