#pragma once
/// \file Small statistics toolkit shared by the analyses: histograms, Gaussian fits with
/// goodness of fit (seed 000 Figs. 6–7), granular temperatures (seed 000 Eq. 18, seed 001
/// Eq. 6) and logarithmic binning over solids fraction (Figs. 8–10).

#include <cstddef>
#include <span>
#include <vector>

namespace riser::postproc {

/// A Gaussian fitted to samples by its first two moments (the maximum-likelihood mean and
/// the N−1 standard deviation of seed 000 sec. 3.1), with standard errors and two
/// goodness-of-fit tests against the fitted normal distribution.
struct GaussianFit {
  std::size_t n = 0;
  double mean = 0.0;
  double sigma = 0.0;           ///< sqrt(Σ (v − v_m)² / (N − 1))
  double se_mean = 0.0;         ///< σ / √N
  double se_sigma = 0.0;        ///< σ / √(2 (N − 1)) (normal theory)
  double chi2 = 0.0;            ///< Pearson χ² over histogram bins with expected count >= 5
  int chi2_dof = 0;             ///< used bins − 3 (normalisation, mean and σ estimated)
  double chi2_p = 0.0;          ///< P(χ²_dof > chi2)
  double ks_d = 0.0;            ///< Kolmogorov–Smirnov distance to the fitted normal CDF
  double ks_p = 0.0;            ///< asymptotic KS p-value (Stephens' correction)
  std::vector<double> edges;    ///< histogram bin edges (bins + 1)
  std::vector<double> density;  ///< histogram as probability density (1/unit of v)
  std::vector<double> fitted;   ///< fitted normal density at bin centres
};

/// Fits a Gaussian; `bins` histogram bins span [min, max] of the samples. Needs n >= 3.
GaussianFit fitGaussian(std::span<const double> samples, int bins);

/// Kolmogorov distribution tail Q_KS(λ) = 2 Σ_k (−1)^(k−1) exp(−2 k² λ²).
double kolmogorovTail(double lambda);

/// Granular temperature from lateral (x) and vertical (y) velocity variances, assuming the
/// unresolved out-of-plane component fluctuates like the lateral one: seed 000 Eq. (18).
inline double temperatureEq18(double var_x, double var_y) { return var_y / 3.0 + 2.0 * var_x / 3.0; }

/// Full three-component granular temperature (seed 001 Eq. 6).
inline double temperature3(double var_x, double var_y, double var_z) { return (var_x + var_y + var_z) / 3.0; }

/// Mass-weighted velocity variances of a set of particles and the resulting granular
/// temperature, seed 001 Eq. (6): var_i = Σ m_p (v_p,i − v̄_i)² / Σ m_p with v̄ mass-weighted.
struct CellTemperature {
  double mass = 0.0;
  double var_x = 0.0, var_y = 0.0, var_z = 0.0;
  double theta = 0.0;
};
CellTemperature massWeightedTemperature(std::span<const double> u, std::span<const double> v,
                                        std::span<const double> w, std::span<const double> mass);

/// Logarithmically spaced bins over [lo, hi]; values outside fall in no bin.
struct LogBins {
  double lo = 1e-6, hi = 1.0;
  int bins = 20;
  /// Bin of v, or −1.
  int index(double v) const;
  std::vector<double> centres() const;  ///< geometric centres
  std::vector<double> edges() const;
};

/// Bins spanning the positive values of `values` (a decade below the smallest at most).
LogBins logBinsFor(std::span<const double> values, int bins);

}  // namespace riser::postproc
