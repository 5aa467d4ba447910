#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/Random.hpp"

using riser::core::RandomStream;
using riser::core::Stream;

TEST(Random, SameAddressSameNumbers) {
  RandomStream a(42, Stream::Test, 7, 3), b(42, Stream::Test, 7, 3);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(a.bits(), b.bits());
}

TEST(Random, DifferentAddressesDiffer) {
  RandomStream a(42, Stream::Test, 7, 3), b(42, Stream::Test, 7, 4), c(42, Stream::Injection, 7, 3),
      d(43, Stream::Test, 7, 3);
  const auto x = a.bits();
  EXPECT_NE(x, b.bits());
  EXPECT_NE(x, c.bits());
  EXPECT_NE(x, d.bits());
}

// Moments of 10^6 uniforms and normals: the tolerances are 5 standard errors
// (mean of U(0,1): sd 1/sqrt(12 N); variance of N(0,1) sample: sd sqrt(2/N)).
TEST(Random, UniformAndNormalMoments) {
  const int n = 1'000'000;
  double su = 0, sn = 0, sn2 = 0, sn4 = 0;
  double umin = 1, umax = 0;
  for (int e = 0; e < n / 1000; ++e) {
    RandomStream r(1, Stream::Test, 0, static_cast<std::uint64_t>(e));
    for (int k = 0; k < 1000; ++k) {
      const double u = r.uniform();
      su += u;
      umin = std::min(umin, u);
      umax = std::max(umax, u);
      const double g = r.normal();
      sn += g;
      sn2 += g * g;
      sn4 += g * g * g * g;
    }
  }
  EXPECT_GT(umin, 0.0);
  EXPECT_LT(umax, 1.0);
  EXPECT_NEAR(su / n, 0.5, 5.0 / std::sqrt(12.0 * n));
  EXPECT_NEAR(sn / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sn2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sn4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));  // var(g^4) = 105 - 9 = 96
}

TEST(Random, BelowIsUniformOverSmallRange) {
  std::vector<int> counts(7, 0);
  RandomStream r(9, Stream::Test, 1, 1);
  const int n = 700'000;
  for (int k = 0; k < n; ++k) ++counts[r.below(7)];
  for (int c : counts) EXPECT_NEAR(c, n / 7.0, 5.0 * std::sqrt(n * (1.0 / 7) * (6.0 / 7)));
}
