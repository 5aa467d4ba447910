// The `none` rule (inelastic hard spheres) against the exact impulse solution, and the factory.
#include <gtest/gtest.h>

#include "agglomeration/CollisionRules.hpp"
#include "agglomeration/InelasticRebound.hpp"
#include "core/Config.hpp"

using namespace riser;
using namespace riser::agglomeration;

namespace {
CollisionPair headOn(double g, double m_i, double m_j) {
  CollisionPair p;
  p.v_i = {g, 0.0, 0.0};
  p.v_j = {0.0, 0.0, 0.0};
  p.normal = {1.0, 0.0, 0.0};
  p.m_i = m_i;
  p.m_j = m_j;
  p.d_i = p.d_j = 1e-6;
  return p;
}
}  // namespace

TEST(InelasticRebound, HeadOnEqualMassesFollowNewtonRestitution) {
  // Exact: for equal masses, v_i' = g (1 - e)/2, v_j' = g (1 + e)/2, so g_n' = -e g_n.
  const double e = 0.6;
  InelasticRebound rule(e);
  CollisionPair p = headOn(2.0, 1.0, 1.0);
  EXPECT_EQ(rule.collide(p), Outcome::Rebound);
  EXPECT_NEAR(p.v_i.x(), 2.0 * (1 - e) / 2, 1e-15);
  EXPECT_NEAR(p.v_j.x(), 2.0 * (1 + e) / 2, 1e-15);
  EXPECT_NEAR(p.normalApproachSpeed(), -e * 2.0, 1e-15);
}

TEST(InelasticRebound, UnequalMassesKeepTangentialAndReverseNormal) {
  const double e = 0.8;
  InelasticRebound rule(e);
  CollisionPair p;
  p.normal = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  p.v_i = {1.0, -0.3, 0.2};
  p.v_j = {-0.5, 0.4, -0.1};
  p.m_i = 1.0;
  p.m_j = 3.0;
  const Eigen::Vector3d g0 = p.v_i - p.v_j;
  const Eigen::Vector3d g0_t = g0 - g0.dot(p.normal) * p.normal;
  const double gn0 = p.normalApproachSpeed();
  ASSERT_GT(gn0, 0.0);
  rule.collide(p);
  const Eigen::Vector3d g1 = p.v_i - p.v_j;
  EXPECT_NEAR(g1.dot(p.normal), -e * gn0, 1e-14);
  EXPECT_NEAR((g1 - g1.dot(p.normal) * p.normal - g0_t).norm(), 0.0, 1e-14);
}

TEST(InelasticRebound, RejectsRestitutionOutsideUnitInterval) {
  EXPECT_THROW(InelasticRebound(1.5), std::invalid_argument);
  EXPECT_THROW(InelasticRebound(-0.1), std::invalid_argument);
}

TEST(CollisionRuleFactory, BuildsNamedRuleAndRejectsUnknownNames) {
  const ParticleMaterial material{1600.0, 1e-6, 0.6};
  auto cfg = core::Config::fromString("cohesion: {hamaker: 1e-19 J}\nagglomeration: {model: none}\n");
  const CohesionParams cohesion = CohesionParams::fromYaml(cfg.root().child("cohesion"));
  auto rule = makeCollisionRule(cfg.root().child("agglomeration"), cohesion, material);
  ASSERT_NE(rule, nullptr);
  EXPECT_EQ(rule->name(), "none");

  auto absent = core::Config::fromString("run: {}\n");  // no section: the seed 000 base case
  EXPECT_EQ(makeCollisionRule(absent.root().child("agglomeration"), cohesion, material)->name(), "iwadate_horio");

  auto bad = core::Config::fromString("agglomeration: {model: sticky}\n");
  EXPECT_THROW(makeCollisionRule(bad.root().child("agglomeration"), cohesion, material), core::ConfigError);
}
