// seed 000 Eqs. (14)-(16): critical velocity at the Table 1 values, its scalings, and the
// sticking update.
#include <gtest/gtest.h>

#include <cmath>

#include "agglomeration/CohesionParams.hpp"
#include "agglomeration/IwadateHorio.hpp"
#include "core/Config.hpp"

using namespace riser;
using namespace riser::agglomeration;

namespace {
IwadateHorioParams table1(double e) {
  IwadateHorioParams p;  // seed 000 Table 1
  p.hamaker = 1e-19;
  p.restitution = e;
  p.contact_distance = 0.4e-9;
  p.limiting_contact_pressure = 5e9;
  p.density = 1600.0;
  return p;
}
}  // namespace

TEST(IwadateHorio, CriticalVelocityAtTable1MatchesThreeSignificantFigures) {
  // Expected values quoted to 3 significant figures, so the tolerance is half a unit in the
  // third figure. (By hand: A/(pi z0^2 sqrt(9 P_p rho_s)) / d = 0.0234457 m/s, times
  // (1-e^2)^0.5/e^2 = 2.2222, 3.4641, 0.9375.)
  EXPECT_NEAR(iwadateHorioCriticalVelocity(table1(0.6), 1e-6), 0.0521, 0.00005);
  EXPECT_NEAR(iwadateHorioCriticalVelocity(table1(0.5), 1e-6), 0.0812, 0.00005);
  EXPECT_NEAR(iwadateHorioCriticalVelocity(table1(0.8), 1e-6), 0.0220, 0.00005);
}

TEST(IwadateHorio, CriticalVelocityScalesAsHamakerOverDiameter) {
  const double v0 = iwadateHorioCriticalVelocity(table1(0.6), 1e-6);
  EXPECT_NEAR(iwadateHorioCriticalVelocity(table1(0.6), 4.3e-6) / v0, 1.0 / 4.3, 1e-14);
  IwadateHorioParams strong = table1(0.6);
  strong.hamaker = 1e-18;  // the seed 000 sweep
  EXPECT_NEAR(iwadateHorioCriticalVelocity(strong, 1e-6) / v0, 10.0, 1e-13);
  const IwadateHorio rule(table1(0.6));
  EXPECT_DOUBLE_EQ(rule.criticalVelocity(1e-6), v0);
}

TEST(IwadateHorio, StickingConservesMomentumAndLosesQuarterMvSquared) {
  // seed 000 Eq. (16) and the text after it: equal masses end with v_i = v_j and lose m v_ij^2/4.
  const IwadateHorio rule(table1(0.6));
  CollisionPair p;
  p.m_i = p.m_j = 8.4e-16;
  p.d_i = p.d_j = 1e-6;
  p.normal = Eigen::Vector3d(1, 2, -0.5).normalized();
  p.v_i = {0.31, -0.2, 0.05};
  p.v_j = p.v_i - 0.04 * p.normal + Eigen::Vector3d(0.0, 0.003, 0.006);  // g_n = 0.04 + small < v_cr
  ASSERT_LT(p.normalApproachSpeed(), rule.criticalVelocity(1e-6));
  const Eigen::Vector3d v_ij = p.v_i - p.v_j;
  const Eigen::Vector3d momentum0 = p.m_i * p.v_i + p.m_j * p.v_j;
  const double ke0 = 0.5 * p.m_i * (p.v_i.squaredNorm() + p.v_j.squaredNorm());
  const Eigen::Vector3d vi_expected = p.v_i - 0.5 * v_ij;  // Eq. (16)
  ASSERT_EQ(rule.collide(p), Outcome::Agglomerate);
  EXPECT_LT((p.v_i - vi_expected).norm(), 1e-16);
  EXPECT_EQ(p.v_i, p.v_j);
  EXPECT_LT((p.m_i * p.v_i + p.m_j * p.v_j - momentum0).norm(), 1e-15 * momentum0.norm());
  const double ke1 = 0.5 * p.m_i * (p.v_i.squaredNorm() + p.v_j.squaredNorm());
  EXPECT_NEAR(ke0 - ke1, p.m_i * v_ij.squaredNorm() / 4.0, 1e-12 * ke0);
}

TEST(IwadateHorio, UnequalMassesTakeTheCentreOfMassVelocity) {
  const IwadateHorio rule(table1(0.6));
  CollisionPair p;
  p.m_i = 1.0;
  p.m_j = 3.0;
  p.d_i = p.d_j = 1e-6;
  p.normal = {0, 0, 1};
  p.v_i = {0.1, 0.0, 0.02};
  p.v_j = {0.0, 0.05, 0.0};
  const Eigen::Vector3d v_cm = (p.v_i + 3.0 * p.v_j) / 4.0;
  ASSERT_EQ(rule.collide(p), Outcome::Agglomerate);
  EXPECT_LT((p.v_i - v_cm).norm(), 1e-16);
  EXPECT_LT((p.v_j - v_cm).norm(), 1e-16);
}

TEST(IwadateHorio, NormalStickingKeepsTangentialSlip) {
  IwadateHorioParams params = table1(0.6);
  params.sticking = Sticking::Normal;
  const IwadateHorio rule(params);
  CollisionPair p;
  p.m_i = p.m_j = 1.0;
  p.d_i = p.d_j = 1e-6;
  p.normal = {1, 0, 0};
  p.v_i = {0.03, 0.2, 0.0};
  p.v_j = {0.0, 0.0, 0.0};
  ASSERT_EQ(rule.collide(p), Outcome::Agglomerate);
  EXPECT_NEAR(p.normalApproachSpeed(), 0.0, 1e-17);
  EXPECT_NEAR((p.v_i - p.v_j).y(), 0.2, 1e-16);
}

TEST(IwadateHorio, FastPairReboundsWithRestitution) {
  const IwadateHorio rule(table1(0.6));
  CollisionPair p;
  p.m_i = p.m_j = 1.0;
  p.d_i = p.d_j = 1e-6;
  p.normal = {1, 0, 0};
  const double vcr = rule.criticalVelocity(1e-6);
  p.v_i = {vcr * (1 + 1e-9), 0, 0};
  p.v_j = {0, 0, 0};
  ASSERT_EQ(rule.collide(p), Outcome::Rebound);
  EXPECT_NEAR(p.normalApproachSpeed(), -0.6 * vcr * (1 + 1e-9), 1e-15);
  p.v_i = {vcr * (1 - 1e-9), 0, 0};
  p.v_j = {0, 0, 0};
  EXPECT_EQ(rule.collide(p), Outcome::Agglomerate);
}

TEST(IwadateHorio, ReadsCohesionSectionAndUsesPairDiameter) {
  auto cfg = core::Config::fromString(
      "cohesion: {hamaker: 1e-18 J, contact_distance: 0.4 nm, limiting_contact_pressure: 5e9 Pa}\n"
      "agglomeration: {model: iwadate_horio, sticking: normal}\n");
  const CohesionParams c = CohesionParams::fromYaml(cfg.root().child("cohesion"));
  const ParticleMaterial mat{1600.0, 1e-6, 0.6};
  const auto p = IwadateHorioParams::fromYaml(cfg.root().child("agglomeration"), c, mat);
  EXPECT_EQ(p.sticking, Sticking::Normal);
  EXPECT_NEAR(iwadateHorioCriticalVelocity(p, 1e-6), 0.521, 0.0005);
}

TEST(IwadateHorio, RigidBodyScalesTheCriticalVelocityToTheBodiesReducedMass) {
  // Eq. (14) is an energy balance at the contact of two primaries, so v_cr^2 mu is fixed: a body
  // of 5 primaries hitting one primary (mu = 5m/6 instead of m/2) sticks below
  // v_cr sqrt(3/5) (dsmc collides rigid bodies with contact_reduced_mass set). Without it the
  // pair's own v_cr applies unchanged.
  const IwadateHorio rule(table1(0.6));
  const double m = 8.4e-16, d = 1e-6, v_cr = rule.criticalVelocity(d);
  CollisionPair p;
  p.m_i = 5.0 * m;
  p.m_j = m;
  p.d_i = p.d_j = d;
  EXPECT_EQ(rule.criticalVelocity(d, p), v_cr);
  p.contact_reduced_mass = 0.5 * m;
  const double v_body = rule.criticalVelocity(d, p);
  EXPECT_NEAR(v_body, v_cr * std::sqrt(0.6), 1e-15 * v_cr);
  p.normal = {1.0, 0.0, 0.0};
  for (const double f : {0.999, 1.001}) {
    CollisionPair q = p;
    q.v_i = {f * v_body, 0.0, 0.0};
    q.v_j = {0.0, 0.0, 0.0};
    EXPECT_EQ(rule.collide(q), f < 1.0 ? Outcome::Agglomerate : Outcome::Rebound) << f;
  }
}
