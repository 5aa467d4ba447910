// Statistical check of the rules' threshold on the kinetic-theory collision kernel: for a
// Maxwellian of granular temperature theta, colliding pairs have a normal approach speed with
// density (g_n / 2 theta) exp(-g_n^2 / 4 theta), so the fraction that sticks is
// 1 - exp(-v_cr^2 / (4 theta)). (The DSMC-box version of this test lives in dsmc/.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "agglomeration/CollisionRules.hpp"
#include "agglomeration/EnergyCriterion.hpp"
#include "agglomeration/IwadateHorio.hpp"
#include "core/Config.hpp"

using namespace riser;
using namespace riser::agglomeration;

namespace {
// Samples collisions by rejection from the hard-sphere kernel: g ~ N(0, 2 theta) per
// component, n isotropic, accepted with probability min(g_n / G, 1), G = 5 sqrt(2 theta):
// g_n > G has probability 3e-7, a bias far below the binomial tolerance. Returns the fraction
// that agglomerated.
double stickingFraction(const CollisionRule& rule, double theta, double mass, int samples) {
  std::mt19937_64 gen(2024);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double sigma_g = std::sqrt(2.0 * theta);
  const double bound = 5.0 * sigma_g;
  int stuck = 0;
  for (int accepted = 0; accepted < samples;) {
    CollisionPair p;
    p.v_i = {sigma_g * normal(gen), sigma_g * normal(gen), sigma_g * normal(gen)};
    p.v_j = Eigen::Vector3d::Zero();
    p.normal = Eigen::Vector3d(normal(gen), normal(gen), normal(gen)).normalized();
    p.m_i = p.m_j = mass;
    p.d_i = p.d_j = 1e-6;
    const double g_n = p.normalApproachSpeed();
    if (g_n <= 0.0 || u(gen) * bound > g_n) continue;
    ++accepted;
    stuck += rule.collide(p) == Outcome::Agglomerate;
  }
  return double(stuck) / samples;
}
}  // namespace

TEST(StickingFraction, MatchesKineticTheoryForBothCohesiveRules) {
  const ParticleMaterial mat{1600.0, 1e-6, 0.6};
  auto cfg = core::Config::fromString("cohesion: {hamaker: 1e-19 J}\n");
  const CohesionParams cohesion = CohesionParams::fromYaml(cfg.root().child("cohesion"));
  const int n = 100000;
  for (const std::string model : {"iwadate_horio", "energy"}) {
    auto a = core::Config::fromString("agglomeration: {model: " + model + "}\n");
    const auto rule = makeCollisionRule(a.root().child("agglomeration"), cohesion, mat);
    const double v_cr = model == "energy" ? dynamic_cast<const EnergyCriterion&>(*rule).criticalVelocity(mat.mass() / 2)
                                          : dynamic_cast<const IwadateHorio&>(*rule).criticalVelocity(1e-6);
    for (double ratio : {0.3, 1.0, 3.0}) {  // v_cr^2 / (4 theta)
      const double theta = v_cr * v_cr / (4.0 * ratio);
      const double expected = 1.0 - std::exp(-ratio);
      // Binomial standard error sqrt(p(1-p)/n) <= 1.6e-3; 4 sigma.
      const double tol = 4.0 * std::sqrt(expected * (1 - expected) / n);
      const double measured = stickingFraction(*rule, theta, mat.mass(), n);
      std::printf("%-14s v_cr^2/4theta = %.1f: sticking fraction %.5f, kinetic theory %.5f, tol %.5f\n",
                  model.c_str(), ratio, measured, expected, tol);
      EXPECT_NEAR(measured, expected, tol) << model << " " << ratio;
    }
  }
}
