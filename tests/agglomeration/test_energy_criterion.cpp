// seed 004 Eqs. (1)-(2): the energy rule with the square-force law (W = F_max x_max exactly)
// and with the van der Waals law (closed form, seed 004 Eq. 23).
#include <gtest/gtest.h>

#include <cmath>

#include "agglomeration/CohesionParams.hpp"
#include "agglomeration/EnergyCriterion.hpp"
#include "agglomeration/SquareForce.hpp"
#include "agglomeration/VanDerWaals.hpp"
#include "core/Config.hpp"

using namespace riser;
using namespace riser::agglomeration;

TEST(EnergyCriterion, SquareForceEnergyIsForceTimesRangeExactly) {
  const SquareForce law({2.5e-8, 3.0e-9});
  const PairGeometry g = PairGeometry::equalSpheres(1e-6);
  EXPECT_NEAR(cohesiveEnergy(law, g), 2.5e-8 * 3.0e-9, 1e-14 * 2.5e-8 * 3.0e-9);
}

TEST(EnergyCriterion, VanDerWaalsEnergyMatchesClosedForm) {
  // F = A R*/(6 x^2) = A d/(24 x^2); closed form W = A R*/6 (1/x_min - 1/x_max)
  // (seed 004 Eqs. 22-23 with R* = r_s/2). Quadrature tolerance 1e-10 relative.
  VanDerWaalsParams p;
  p.hamaker = 1e-19;
  p.cutoff_distance = 4e-10;
  p.max_separation = 4e-7;
  const VanDerWaals law(p);
  for (double d : {1e-6, 4.3e-6, 50e-6}) {
    const PairGeometry g = PairGeometry::equalSpheres(d);
    const double exact = p.hamaker * g.effectiveRadius() / 6.0 * (1.0 / p.cutoff_distance - 1.0 / p.max_separation);
    EXPECT_NEAR(cohesiveEnergy(law, g), exact, 1e-9 * exact) << d;
  }
  EXPECT_NEAR(law.force(1e-10, PairGeometry::equalSpheres(1e-6)), 1e-19 * 1e-6 / (24 * 16e-20), 1e-22);  // Eq. 11 held at s_cut
}

TEST(EnergyCriterion, CriticalVelocityFromSquareForceAndReducedMass) {
  // Eq. (2) with m the reduced mass (seed 004: "m is the reduced particle mass").
  const double f = 2.5e-8, x = 3.0e-9, e = 0.6, m = 8.0e-16;
  EnergyCriterionParams p;
  p.cohesive_energy = cohesiveEnergy(SquareForce({f, x}), PairGeometry::equalSpheres(1e-6));
  p.restitution = e;
  const EnergyCriterion rule(p);
  const double mu = m / 2.0;
  const double vcrit = std::sqrt(2.0 * f * x * (1 - e * e) / (mu * e * e));
  EXPECT_NEAR(rule.criticalVelocity(mu), vcrit, 1e-12 * vcrit);
}

TEST(EnergyCriterion, RigidBodyUsesTheBodiesReducedMass) {
  // A rigid body of 5 primaries hitting one primary: Eq. (2) with m = 5m/6, the reduced mass of
  // the two colliding bodies (W stays that of the primaries in contact).
  EnergyCriterionParams p;
  p.cohesive_energy = 1e-17;
  p.restitution = 0.7;
  const EnergyCriterion rule(p);
  const double m = 8e-16, vc = rule.criticalVelocity(5.0 * m / 6.0);
  EXPECT_NEAR(vc, std::sqrt(2.0 * 1e-17 * (1.0 - 0.49) / (5.0 * m / 6.0 * 0.49)), 1e-12 * vc);
  for (const double f : {0.999, 1.001}) {
    CollisionPair pair;
    pair.m_i = 5.0 * m;
    pair.m_j = m;
    pair.d_i = pair.d_j = 1e-6;
    pair.contact_reduced_mass = 0.5 * m;
    pair.normal = {0, 1, 0};
    pair.v_i = {0, f * vc, 0};
    pair.v_j = {0, 0, 0};
    EXPECT_EQ(rule.collide(pair), f < 1.0 ? Outcome::Agglomerate : Outcome::Rebound) << f;
  }
}

TEST(EnergyCriterion, ThresholdAndCohesiveReboundSpeed) {
  // Below v_crit the pair sticks; above, it separates with v_f = e sqrt(g^2 - v_crit^2), the
  // speed left after KE_f = e^2 (KE_i + W) - W (seed 004, before Eq. 2).
  EnergyCriterionParams p;
  p.cohesive_energy = 1e-17;
  p.restitution = 0.7;
  const EnergyCriterion rule(p);
  CollisionPair pair;
  pair.m_i = pair.m_j = 8e-16;
  pair.d_i = pair.d_j = 1e-6;
  pair.normal = {0, 1, 0};
  const double vc = rule.criticalVelocity(pair.reducedMass());
  pair.v_i = {0, 0.999 * vc, 0};
  pair.v_j = {0, 0, 0};
  EXPECT_EQ(rule.collide(pair), Outcome::Agglomerate);
  const double g = 1.5 * vc;
  pair.v_i = {0, g, 0};
  pair.v_j = {0, 0, 0};
  EXPECT_EQ(rule.collide(pair), Outcome::Rebound);
  const double vf = -pair.normalApproachSpeed();
  EXPECT_NEAR(vf, 0.7 * std::sqrt(g * g - vc * vc), 1e-13 * g);
  // Energy check of the same statement: 0.5 mu vf^2 = e^2 (0.5 mu g^2 + W) - W.
  const double mu = pair.reducedMass();
  EXPECT_NEAR(0.5 * mu * vf * vf, 0.49 * (0.5 * mu * g * g + 1e-17) - 1e-17, 1e-12 * mu * g * g);
}

TEST(EnergyCriterion, BuildsFromYamlWithSquareForceLaw) {
  auto cfg = core::Config::fromString(
      "cohesion: {force_law: {model: square_force, max_force: 25 nN, max_separation: 3 nm}}\n"
      "agglomeration: {model: energy, cohesive_rebound: false}\n");
  const CohesionParams c = CohesionParams::fromYaml(cfg.root().child("cohesion"));
  EXPECT_EQ(c.force_law->name(), "square_force");
  const ParticleMaterial mat{1600.0, 1e-6, 0.6};
  const auto p = EnergyCriterionParams::fromYaml(cfg.root().child("agglomeration"), c, mat);
  EXPECT_NEAR(p.cohesive_energy, 25e-9 * 3e-9, 1e-12 * 75e-18);
  EXPECT_FALSE(p.cohesive_rebound);
}
