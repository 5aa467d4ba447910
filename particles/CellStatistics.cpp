#include "particles/CellStatistics.hpp"

#include <algorithm>
#include <span>

namespace riser::particles {

CellMoments cellMoments(const Parcels& parcels, const core::Grid& grid) {
  const std::size_t cells = grid.cells();
  CellMoments m;
  m.count.assign(cells, 0.0);
  m.temperature.assign(cells, 0.0);
  for (int d = 0; d < 3; ++d) {
    m.mean[d].assign(cells, 0.0);
    m.variance[d].assign(cells, 0.0);
  }
  std::vector<double> weight(cells, 0.0);
  const auto x = parcels.x(), y = parcels.y(), w = parcels.weight();
  const std::span<const double> vel[3] = {parcels.u(), parcels.v(), parcels.w()};
  const auto cellOf = [&](std::size_t p) { return grid.index(grid.column(x[p]), grid.row(y[p])); };
  for (std::size_t p = 0; p < parcels.size(); ++p) {
    const std::size_t c = cellOf(p);
    m.count[c] += 1.0;
    weight[c] += w[p];
    for (int d = 0; d < 3; ++d) m.mean[d][c] += w[p] * vel[d][p];
  }
  for (int d = 0; d < 3; ++d) {
    for (std::size_t c = 0; c < cells; ++c) m.mean[d][c] = weight[c] > 0 ? m.mean[d][c] / weight[c] : 0.0;
  }
  for (std::size_t p = 0; p < parcels.size(); ++p) {
    const std::size_t c = cellOf(p);
    for (int d = 0; d < 3; ++d)
      m.variance[d][c] += w[p] * (vel[d][p] - m.mean[d][c]) * (vel[d][p] - m.mean[d][c]);
  }
  for (std::size_t c = 0; c < cells; ++c) {
    // Unbiased sample variance: weighted sum of squares / weight x n / (n - 1).
    const double n = m.count[c], bessel = n >= 2 ? n / (n - 1.0) : 0.0;
    for (int d = 0; d < 3; ++d) m.variance[d][c] = n >= 2 ? bessel * m.variance[d][c] / weight[c] : 0.0;
    m.temperature[c] = (m.variance[0][c] + m.variance[1][c] + m.variance[2][c]) / 3.0;  // seed 001 Eq. (6)
  }
  return m;
}

std::vector<double> subcellTemperature(const Parcels& parcels, const Binning& binning) {
  const std::size_t bins = binning.bins(), per_cell = static_cast<std::size_t>(binning.subcellsPerCell());
  std::vector<double> n(bins, 0.0), sum(3 * bins, 0.0), sum2(3 * bins, 0.0);
  const std::span<const double> vel[3] = {parcels.u(), parcels.v(), parcels.w()};
  for (std::size_t k = 0; k < parcels.size(); ++k) {
    const std::size_t b = binning.binOf(parcels.x()[k], parcels.y()[k], parcels.z()[k]);
    n[b] += 1.0;
    for (int d = 0; d < 3; ++d) {
      sum[3 * b + d] += vel[d][k];
      sum2[3 * b + d] += vel[d][k] * vel[d][k];
    }
  }
  // One pass (sums of v and v^2), unlike cellMoments' two: kept so that run.h5 stays
  // bit-identical to earlier runs; the two-pass form would move this field by up to 2e-8
  // relative where the sub-cell mean dwarfs the spread (measured on the quickstart).
  std::vector<double> theta(binning.grid->cells(), 0.0), weight(binning.grid->cells(), 0.0);
  for (std::size_t b = 0; b < bins; ++b) {
    if (n[b] < 2.0) continue;
    double var = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double mean = sum[3 * b + d] / n[b];
      var += std::max(0.0, (sum2[3 * b + d] - n[b] * mean * mean) / (n[b] - 1.0));
    }
    theta[b / per_cell] += n[b] * var / 3.0;
    weight[b / per_cell] += n[b];
  }
  for (std::size_t c = 0; c < theta.size(); ++c) theta[c] = weight[c] > 0 ? theta[c] / weight[c] : 0.0;
  return theta;
}

}  // namespace riser::particles
