// JKR adhesion in hertz_mindlin (seed 002 Eqs. 8-9): the static force law at its two exact
// points and the elastic sticking velocity of a two-particle collision.

#include <gtest/gtest.h>

#include <cmath>

#include "dem_test_util.hpp"

namespace riser::dem {
namespace {
using test::DIAMETER;

constexpr double GAMMA = 0.05;  // J/m^2

HertzMindlinParams jkrParams(double e) {
  HertzMindlinParams p;
  p.restitution = e;
  p.friction = 0.0;
  p.surface_energy = GAMMA;
  return p;
}

PairProperties equalPair() { return {0.5 * test::particleMass(), 0.25 * DIAMETER, Partner::Particle}; }

TEST(Jkr, ZeroLoadAndBreakForcesAreExact) {
  const HertzMindlin law(jkrParams(1.0));
  const PairProperties pair = equalPair();
  const double r = pair.r_eff, e = law.effectiveModulus();
  const double f_c = 3.0 * core::PI * GAMMA * r;  // pull-off force of Eq. (8) (errata: Eq. 11 has 1.5)
  // Zero load: F(a0) = 0 in Eq. (8) gives a0^3 = 9 pi gamma R*^2 / E*; delta from Eq. (9).
  const double a0 = std::cbrt(9.0 * core::PI * GAMMA * r * r / e);
  const double delta0 = a0 * a0 / r - std::sqrt(4.0 * core::PI * GAMMA * a0 / e);
  EXPECT_NEAR(law.normalForce(delta0, 0.0, pair), 0.0, 1e-9 * f_c);
  EXPECT_NEAR(law.contactRadius(delta0, pair), a0, 1e-9 * a0);
  // Fixed-grips break: the force there is -(5/9) of the pull-off force (seed 002, after Eq. 10).
  const double delta_c = law.breakOverlap(pair);
  EXPECT_LT(delta_c, 0.0);
  // a(delta) has a fold at a_c (d delta/da = 0), so inverting Eq. (9) there is accurate only to
  // ~sqrt(machine epsilon) in a: tolerance 1e-6 F_c.
  EXPECT_NEAR(law.normalForce(delta_c, 0.0, pair), -5.0 / 9.0 * f_c, 1e-6 * f_c);
  // Load-controlled pull-off: the minimum of F over the stable branch is -F_c, reached at
  // a^{3/2} = 1.5 R* sqrt(pi gamma / E*), which is on the stable branch (a > a_c).
  const double a_min = std::pow(1.5 * r * std::sqrt(core::PI * GAMMA / e), 2.0 / 3.0);
  const double delta_min = a_min * a_min / r - std::sqrt(4.0 * core::PI * GAMMA * a_min / e);
  EXPECT_NEAR(law.normalForce(delta_min, 0.0, pair), -f_c, 1e-9 * f_c);
}

/// Elastic (e = 1) JKR collision at relative speed v: true if the pair is still in contact
/// after it had time to separate.
bool jkrSticks(double v) {
  const double side = 40.0 * DIAMETER;
  DemStepSetup s = test::periodicSetup(side, std::make_unique<HertzMindlin>(jkrParams(1.0)), 500.0);
  s.dem.impact_speed = 1.0;
  DemStep dem(std::move(s));
  const double gap = 1e-3 * DIAMETER;
  dem.add({{.x = 0.5 * side - 0.5 * (DIAMETER + gap), .y = 0.5 * side, .u = 0.5 * v, .diameter = DIAMETER,
            .density = test::DENSITY}});
  dem.add({{.x = 0.5 * side + 0.5 * (DIAMETER + gap), .y = 0.5 * side, .u = -0.5 * v, .diameter = DIAMETER,
            .density = test::DENSITY}});
  const double t_end = gap / v + 20.0 * dem.contactDuration();
  while (dem.time() < t_end) dem.step(dem.timeStep());
  return dem.touchingContacts() > 0;
}

TEST(Jkr, ElasticStickingVelocityFromHysteresis) {
  // Without damping the only loss is the JKR hysteresis: the contact snaps in at delta = 0 and
  // is loaded and unloaded along the same curve for delta > 0, but the neck is stretched from
  // 0 to delta_c < 0 against the attraction: W = -int_{delta_c}^{0} F d delta. So the pair
  // sticks below v_s = sqrt(2 W / m*). W by Simpson's rule on 2000 intervals (exact to 1e-8);
  // the break is resolved to one step, v dt / |delta_c| ~ 1e-3 in W; tolerance 2%.
  const HertzMindlin law(jkrParams(1.0));
  const PairProperties pair = equalPair();
  const double expected = std::sqrt(2.0 * test::jkrHysteresisWork(law, pair) / pair.m_eff);
  const double measured = test::stickingVelocity(jkrSticks, expected, 1e-3);
  ASSERT_FALSE(std::isnan(measured)) << "[0.3, 3] v_s does not bracket the sticking velocity";
  EXPECT_NEAR(measured, expected, 0.02 * expected);
  RecordProperty("vs_ratio", std::to_string(measured / expected));
  RecordProperty("vs", std::to_string(expected));
}

}  // namespace
}  // namespace riser::dem
