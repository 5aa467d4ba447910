// seed 000 Eq. (22) against a hand computation, and the `cohesion.hamaker` input forms.
#include <gtest/gtest.h>

#include <cmath>

#include "agglomeration/CohesionParams.hpp"
#include "agglomeration/Hamaker.hpp"
#include "core/Config.hpp"

using namespace riser;
using namespace riser::agglomeration;

namespace {
LifshitzParams table2() {  // seed 000 Table 2 (CaCO3), in air
  LifshitzParams p;
  p.dielectric = 6.14;
  p.refractive_index = 1.545;
  p.absorption_frequency = 3.0e15;
  p.temperature = 300.0;
  return p;
}
}  // namespace

TEST(Lifshitz, Table2InputsAgainstHandComputation) {
  // By hand, with CODATA k = 1.380649e-23 J/K and h = 6.62607015e-34 J s:
  //   zero-frequency: 0.75 * k * 300 * (5.14/7.14)^2 = 3.1064603e-21 * 0.51823867 = 1.6099e-21 J
  //   dispersion: 3 h nu_e/(16 sqrt 2) = 5.9634631e-18/22.627417 = 2.6355033e-19 J, times
  //   (1.545^2 - 1)^2/(1.545^2 + 1)^1.5 = 1.9238384/6.2334374 = 0.30863202 -> 8.1340e-20 J.
  const double zero = 0.75 * 1.380649e-23 * 300.0 * std::pow(5.14 / 7.14, 2);
  const double n2 = 1.545 * 1.545;
  const double disp = 3.0 * 6.62607015e-34 * 3.0e15 / (16.0 * std::sqrt(2.0)) * std::pow(n2 - 1.0, 2) /
                      std::pow(n2 + 1.0, 1.5);
  EXPECT_NEAR(lifshitzZeroFrequencyTerm(table2()), zero, 1e-14 * zero);
  EXPECT_NEAR(lifshitzDispersionTerm(table2()), disp, 1e-14 * disp);
  EXPECT_NEAR(zero, 1.6099e-21, 0.0001e-21);  // the hand numbers above, to their 5 figures
  EXPECT_NEAR(disp, 8.1340e-20, 0.0001e-20);
  // Total 8.29e-20 J, not the 1.198e-19 J the seed uses (seed errata, docs/agglomeration.md).
  EXPECT_NEAR(lifshitzHamaker(table2()), 8.29e-20, 0.005e-20);
}

TEST(Lifshitz, IdenticalMediumGivesZero) {
  LifshitzParams p = table2();
  p.medium_dielectric = p.dielectric;
  p.medium_refractive_index = p.refractive_index;
  EXPECT_EQ(lifshitzHamaker(p), 0.0);
}

TEST(CohesionParams, ExplicitValueWinsAndLifshitzIsReported) {
  auto both = core::Config::fromString(
      "cohesion:\n  hamaker:\n    value: 1.198e-19 J\n    lifshitz: {dielectric: 6.14, refractive_index: 1.545,"
      " absorption_frequency: 3e15 Hz, temperature: 300 K}\n");
  const CohesionParams p = CohesionParams::fromYaml(both.root().child("cohesion"));
  EXPECT_DOUBLE_EQ(p.hamaker, 1.198e-19);
  ASSERT_TRUE(p.hamaker_lifshitz.has_value());
  EXPECT_NEAR(*p.hamaker_lifshitz, 8.29e-20, 0.005e-20);
  both.checkAllKeysUsed();

  auto only = core::Config::fromString(
      "cohesion: {hamaker: {lifshitz: {dielectric: 6.14, refractive_index: 1.545, absorption_frequency: 3e15 Hz,"
      " temperature: 300 K, medium_dielectric: 1, medium_refractive_index: 1}}}\n");
  const CohesionParams q = CohesionParams::fromYaml(only.root().child("cohesion"));
  EXPECT_DOUBLE_EQ(q.hamaker, *q.hamaker_lifshitz);
  only.checkAllKeysUsed();

  auto plain = core::Config::fromString("cohesion: {hamaker: 1e-18 J}\n");
  const CohesionParams r = CohesionParams::fromYaml(plain.root().child("cohesion"));
  EXPECT_DOUBLE_EQ(r.hamaker, 1e-18);
  EXPECT_FALSE(r.hamaker_lifshitz.has_value());
  EXPECT_EQ(r.force_law->name(), "van_der_waals");
}

TEST(CohesionParams, DefaultsAreSeed000Table1) {
  auto cfg = core::Config::fromString("run: {}\n");
  const CohesionParams p = CohesionParams::fromYaml(cfg.root().child("cohesion"));
  EXPECT_DOUBLE_EQ(p.hamaker, 1e-19);
  EXPECT_DOUBLE_EQ(p.contact_distance, 4e-10);
  EXPECT_DOUBLE_EQ(p.limiting_contact_pressure, 5e9);
}
