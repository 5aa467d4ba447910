#include "postproc/Statistics.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/Constants.hpp"

namespace riser::postproc {

double kolmogorovTail(double lambda) {
  if (lambda < 0.2) return 1.0;  // the series converges slowly there and Q is 1 to 1e-16
  double sum = 0.0, sign = 1.0;
  for (int k = 1; k <= 100; ++k) {
    const double term = sign * std::exp(-2.0 * k * k * lambda * lambda);
    sum += term;
    if (std::abs(term) < 1e-16 * std::abs(sum)) break;
    sign = -sign;
  }
  return std::clamp(2.0 * sum, 0.0, 1.0);
}

namespace {

void goodnessOfFit(std::span<const double> samples, GaussianFit& f) {
  // KS: sorted samples against the fitted normal CDF.
  std::vector<double> sorted(samples.begin(), samples.end());
  std::sort(sorted.begin(), sorted.end());
  const double n = static_cast<double>(sorted.size());
  double d = 0.0;
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const double cdf = gsl_cdf_gaussian_P(sorted[k] - f.mean, f.sigma);
    d = std::max({d, cdf - static_cast<double>(k) / n, static_cast<double>(k + 1) / n - cdf});
  }
  f.ks_d = d;
  const double sn = std::sqrt(n);
  f.ks_p = kolmogorovTail((sn + 0.12 + 0.11 / sn) * d);  // Stephens (1970), Numerical Recipes 14.3

  // χ² over the histogram bins whose expected count is at least 5.
  const std::size_t bins = f.edges.size() - 1;
  const double width = f.edges[1] - f.edges[0];
  int used = 0;
  f.chi2 = 0.0;
  for (std::size_t b = 0; b < bins; ++b) {
    const double expected = n * (gsl_cdf_gaussian_P(f.edges[b + 1] - f.mean, f.sigma) -
                                 gsl_cdf_gaussian_P(f.edges[b] - f.mean, f.sigma));
    if (expected < 5.0) continue;
    const double observed = f.density[b] * n * width;
    f.chi2 += (observed - expected) * (observed - expected) / expected;
    ++used;
  }
  f.chi2_dof = std::max(1, used - 3);
  f.chi2_p = gsl_cdf_chisq_Q(f.chi2, f.chi2_dof);
}

}  // namespace

GaussianFit fitGaussian(std::span<const double> samples, int bins) {
  if (samples.size() < 3 || bins < 2) throw std::invalid_argument("fitGaussian: need >= 3 samples and >= 2 bins");
  GaussianFit f;
  f.n = samples.size();
  const double n = static_cast<double>(f.n);
  double sum = 0.0;
  for (double v : samples) sum += v;
  f.mean = sum / n;
  double ss = 0.0;
  for (double v : samples) ss += (v - f.mean) * (v - f.mean);
  f.sigma = std::sqrt(ss / (n - 1.0));  // seed 000 sec. 3.1
  f.se_mean = f.sigma / std::sqrt(n);
  f.se_sigma = f.sigma / std::sqrt(2.0 * (n - 1.0));

  const auto [lo_it, hi_it] = std::minmax_element(samples.begin(), samples.end());
  double lo = *lo_it, hi = *hi_it;
  if (!(hi > lo)) { lo -= 0.5; hi += 0.5; }
  const double width = (hi - lo) / bins;
  f.edges.resize(static_cast<std::size_t>(bins) + 1);
  for (int b = 0; b <= bins; ++b) f.edges[static_cast<std::size_t>(b)] = lo + b * width;
  f.density.assign(static_cast<std::size_t>(bins), 0.0);
  for (double v : samples) {
    const int b = std::min(bins - 1, static_cast<int>((v - lo) / width));
    f.density[static_cast<std::size_t>(b)] += 1.0 / (n * width);
  }
  f.fitted.resize(static_cast<std::size_t>(bins));
  for (int b = 0; b < bins; ++b) {
    const double z = (lo + (b + 0.5) * width - f.mean) / f.sigma;
    f.fitted[static_cast<std::size_t>(b)] = f.sigma > 0.0 ? std::exp(-0.5 * z * z) / (f.sigma * std::sqrt(2.0 * core::PI)) : 0.0;
  }
  if (f.sigma > 0.0) goodnessOfFit(samples, f);
  return f;
}

CellTemperature massWeightedTemperature(std::span<const double> u, std::span<const double> v,
                                        std::span<const double> w, std::span<const double> mass) {
  CellTemperature t;
  double mu = 0.0, mv = 0.0, mw = 0.0;
  for (std::size_t p = 0; p < mass.size(); ++p) {
    t.mass += mass[p];
    mu += mass[p] * u[p];
    mv += mass[p] * v[p];
    mw += mass[p] * w[p];
  }
  if (!(t.mass > 0.0)) return t;
  mu /= t.mass;
  mv /= t.mass;
  mw /= t.mass;
  for (std::size_t p = 0; p < mass.size(); ++p) {
    t.var_x += mass[p] * (u[p] - mu) * (u[p] - mu);
    t.var_y += mass[p] * (v[p] - mv) * (v[p] - mv);
    t.var_z += mass[p] * (w[p] - mw) * (w[p] - mw);
  }
  t.var_x /= t.mass;  // seed 001 Eq. (6)
  t.var_y /= t.mass;
  t.var_z /= t.mass;
  t.theta = temperature3(t.var_x, t.var_y, t.var_z);
  return t;
}

int LogBins::index(double v) const {
  if (!(v >= lo) || !(v < hi)) return -1;
  const int b = static_cast<int>(bins * std::log(v / lo) / std::log(hi / lo));
  return std::clamp(b, 0, bins - 1);
}

std::vector<double> LogBins::edges() const {
  std::vector<double> e(static_cast<std::size_t>(bins) + 1);
  for (int b = 0; b <= bins; ++b) e[static_cast<std::size_t>(b)] = lo * std::pow(hi / lo, static_cast<double>(b) / bins);
  return e;
}

std::vector<double> LogBins::centres() const {
  const std::vector<double> e = edges();
  std::vector<double> c(static_cast<std::size_t>(bins));
  for (std::size_t b = 0; b < c.size(); ++b) c[b] = std::sqrt(e[b] * e[b + 1]);
  return c;
}

LogBins logBinsFor(std::span<const double> values, int bins) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (double v : values) {
    if (v > 0.0) { lo = std::min(lo, v); hi = std::max(hi, v); }
  }
  if (!(hi > 0.0)) return LogBins{1e-6, 1.0, bins};
  if (!(hi > lo)) { lo = 0.5 * lo; hi = 2.0 * hi; }
  return LogBins{lo, std::nextafter(hi, 2.0 * hi), bins};  // hi itself falls in the last bin
}

}  // namespace riser::postproc
