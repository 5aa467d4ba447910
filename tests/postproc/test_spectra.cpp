// Welch power spectra (Hann window, FFTW) of synthetic probe signals.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/Constants.hpp"
#include "core/Random.hpp"
#include "postproc/Spectra.hpp"

namespace riser::postproc {
namespace {

std::vector<double> sineWithNoise(std::size_t n, double dt, double f0, double amplitude, double noise, std::uint64_t entity) {
  core::RandomStream rng(11, core::Stream::Test, 2, entity);
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = 0.3 + amplitude * std::sin(2.0 * core::PI * f0 * k * dt) + noise * rng.normal();
  return x;
}

TEST(Spectra, AutomaticSegmentGivesAtLeastEightSegments) {
  EXPECT_EQ(automaticSegment(16384), 2048);  // 2048 * 4.5 = 9216 <= 16384 < 4096 * 4.5
  EXPECT_EQ(automaticSegment(100), 16);
  EXPECT_EQ(automaticSegment(10), 10);
}

TEST(Spectra, PeakAtTheSineFrequencyWithinOneBin) {
  const double dt = 1e-3, f0 = 37.3;  // Hz, deliberately between bins
  const std::vector<double> x = sineWithNoise(16384, dt, f0, 1.0, 1.0, 1);
  WelchEstimator welch(automaticSegment(x.size()), 0.5);
  const Spectrum s = welch.estimate(x, dt);
  const double df = s.frequency[1] - s.frequency[0];
  EXPECT_NEAR(df, 1.0 / (2048 * dt), 1e-12);
  EXPECT_EQ(s.segments, 15);
  EXPECT_NEAR(s.dominantFrequency(), f0, df);
}

TEST(Spectra, BinCentredSineLandsInItsBin) {
  const double dt = 0.01;
  const int segment = 256;
  const double f0 = 20 * (1.0 / (segment * dt));  // exactly bin 20
  const std::vector<double> x = sineWithNoise(4096, dt, f0, 0.5, 0.2, 2);
  WelchEstimator welch(segment, 0.5);
  const Spectrum s = welch.estimate(x, dt);
  EXPECT_DOUBLE_EQ(s.dominantFrequency(), s.frequency[20]);
}

// Parseval: sum P df is the windowed-energy estimate of the variance. For white noise its
// relative standard deviation per Hann segment of length L is sqrt(2 sum w^4)/sum w^2 =
// 1.97/sqrt(L) (sum w^2 = 3L/8, sum w^4 = 35L/128) = 4.4 % for L = 2048; averaging 15
// half-overlapping segments (Hann overlap correlation of the estimates 0.17^2 ~ 0.03, negligible)
// gives 1.1 %. Tolerance 5 % is 4.4 of those standard deviations. The mean level of a
// one-sided density of white noise is 2 sigma^2 / f_s.
TEST(Spectra, WhiteNoiseParsevalAndLevel) {
  const double dt = 1e-3, sigma = 2.0;
  const std::vector<double> x = sineWithNoise(16384, dt, 1.0, 0.0, sigma, 3);
  WelchEstimator welch(2048, 0.5);
  const Spectrum s = welch.estimate(x, dt);
  const double df = s.frequency[1];
  double power = 0.0, level = 0.0;
  for (std::size_t k = 0; k < s.psd.size(); ++k) power += s.psd[k] * df;
  for (std::size_t k = 1; k + 1 < s.psd.size(); ++k) level += s.psd[k];
  level /= static_cast<double>(s.psd.size() - 2);
  EXPECT_NEAR(power, sigma * sigma, 0.05 * sigma * sigma);
  EXPECT_NEAR(level, 2.0 * sigma * sigma * dt, 0.05 * 2.0 * sigma * sigma * dt);
  // The mean is removed per segment: no power at 0 Hz beyond the window's leakage.
  EXPECT_LT(s.psd[0], 0.5 * level);
}

}  // namespace
}  // namespace riser::postproc
