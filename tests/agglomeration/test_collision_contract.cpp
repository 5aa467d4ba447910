// Contract over every registered collision rule (CONVENTIONS.md, pattern 12): for random
// approaching pairs, momentum is conserved to round-off, kinetic energy never increases, and
// receding pairs are left untouched. Rules are built from YAML exactly as dsmc/ builds them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "agglomeration/CollisionRules.hpp"
#include "core/Config.hpp"

using namespace riser;
using namespace riser::agglomeration;

namespace {

double kinetic(const CollisionPair& p) { return 0.5 * (p.m_i * p.v_i.squaredNorm() + p.m_j * p.v_j.squaredNorm()); }
Eigen::Vector3d momentum(const CollisionPair& p) { return p.m_i * p.v_i + p.m_j * p.v_j; }

// Velocity scales log-uniform in [0.01, 1] m/s straddle both critical velocities at the Table 1
// values (0.052 m/s for Eq. 14, 0.30 m/s for Eq. 2 with the vdW law), so every rule takes both
// of its branches in the sample (checked below).
CollisionPair randomPair(std::mt19937_64& gen, const ParticleMaterial& mat) {
  std::uniform_real_distribution<double> log_scale(std::log(0.01), std::log(1.0));
  std::normal_distribution<double> n(0.0, std::exp(log_scale(gen)));
  std::uniform_real_distribution<double> u(0.5, 2.0);
  CollisionPair p;
  p.v_i = {n(gen), n(gen), n(gen)};
  p.v_j = {n(gen), n(gen), n(gen)};
  p.normal = Eigen::Vector3d(n(gen), n(gen), n(gen)).normalized();
  const double si = u(gen), sj = u(gen);
  p.d_i = mat.diameter * si;
  p.d_j = mat.diameter * sj;
  p.m_i = mat.mass() * si * si * si;
  p.m_j = mat.mass() * sj * sj * sj;
  return p;
}

class EveryRule : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryRule, ConservesMomentumNeverGainsEnergyIgnoresRecedingPairs) {
  const ParticleMaterial mat{1600.0, 1e-6, 0.6};
  auto cfg = core::Config::fromString("cohesion: {hamaker: 1e-19 J}\nagglomeration: {model: " + GetParam() + "}\n");
  const CohesionParams cohesion = CohesionParams::fromYaml(cfg.root().child("cohesion"));
  const auto rule = makeCollisionRule(cfg.root().child("agglomeration"), cohesion, mat);
  ASSERT_EQ(rule->name(), GetParam());
  std::mt19937_64 gen(12345);
  int approached = 0;
  int stuck = 0;
  for (int k = 0; k < 20000; ++k) {
    CollisionPair p = randomPair(gen, mat);
    const CollisionPair before = p;
    const Outcome out = rule->collide(p);
    const double p_scale = before.m_i * before.v_i.norm() + before.m_j * before.v_j.norm();
    // Round-off: a few ulps of the largest momentum term.
    ASSERT_LE((momentum(p) - momentum(before)).norm(), 1e-14 * p_scale);
    ASSERT_LE(kinetic(p), kinetic(before) * (1.0 + 1e-14));
    if (before.normalApproachSpeed() <= 0.0) {
      ASSERT_EQ(out, Outcome::Rebound);
      ASSERT_EQ(p.v_i, before.v_i);
      ASSERT_EQ(p.v_j, before.v_j);
    } else {
      ++approached;
      ASSERT_LE(p.normalApproachSpeed(), 1e-15);  // no interpenetrating exit
      if (out == Outcome::Agglomerate) ++stuck;
    }
  }
  EXPECT_GT(approached, 5000);
  if (GetParam() != "none") {
    EXPECT_GT(stuck, 100);
    EXPECT_LT(stuck, approached - 100);
  } else {
    EXPECT_EQ(stuck, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, EveryRule, ::testing::ValuesIn(collisionRules().names()),
                         [](const auto& info) { return info.param; });

}  // namespace
