#include "postproc/CollisionFrequency.hpp"

#include <cmath>

#include "core/Constants.hpp"

namespace riser::postproc {

double radialDistributionCS(double eps) { return (1.0 - 0.5 * eps) / std::pow(1.0 - eps, 3); }

double collisionFrequencyPerPair(double eps, double d, double theta) {
  // seed 000 Eq. (19); the seed prints the prefactor as 6.77 = 12/sqrt(pi).
  return 12.0 / std::sqrt(core::PI) * (eps / d) * radialDistributionCS(eps) * std::sqrt(std::max(0.0, theta));
}

void CollisionFrequency::begin(int /*pass*/, const RunInfo& info) {
  const std::size_t cells = info.grid().cells();
  m_diameter = info.run.particles().diameter;
  for (auto* v : {&m_eps, &m_collisions, &m_steps, &m_kt, &m_weight, &m_theta, &m_kt_sub}) v->assign(cells, 0.0);
  m_have_sub = info.run.hasField(Field::GranularTemperatureSubcell);
  m_frames = 0;
  m_first = true;
}

void CollisionFrequency::frame(int /*pass*/, const FieldFrame& f) {
  // Reads ε_s, parcel counts, variances and the per-interval counts; writes per-cell sums.
  const auto eps = f[Field::SolidsFraction], n = f[Field::ParcelCount];
  const auto vx = f[Field::SolidsVelocityVarX], vy = f[Field::SolidsVelocityVarY];
  const auto col = f[Field::Collisions], steps = f[Field::ParcelSteps];
  for (std::size_t c = 0; c < eps.size(); ++c) {
    m_eps[c] += eps[c];
    if (!m_first) {  // counts of frame k cover (t_k-1, t_k]: the window starts at its first frame
      m_collisions[c] += col[c];
      m_steps[c] += steps[c];
    }
    if (n[c] < 2.0) continue;
    const double theta = temperatureEq18(vx[c], vy[c]);  // seed 000 Eq. (18), within the cell
    m_kt[c] += n[c] * collisionRatePerParticle(eps[c], m_diameter, theta);
    m_weight[c] += n[c];
    m_theta[c] += n[c] * theta;
    if (m_have_sub) m_kt_sub[c] += n[c] * collisionRatePerParticle(eps[c], m_diameter, f[Field::GranularTemperatureSubcell][c]);
  }
  m_first = false;
  ++m_frames;
}

void CollisionFrequency::finish(const RunInfo& info, PostOutput& out) {
  const double dt = info.run.particles().time_step;
  const bool have_dt = std::isfinite(dt) && dt > 0.0;
  if (!have_dt) out.summary(name(), "note", "particle time step unknown: no /particles time_step and no particles.time_step in /config resolved; DSMC rate not computed");
  const std::size_t cells = info.grid().cells();
  std::vector<double> mean_eps(cells);
  for (std::size_t c = 0; c < cells; ++c) mean_eps[c] = m_frames ? m_eps[c] / static_cast<double>(m_frames) : 0.0;
  const LogBins bins = logBinsFor(mean_eps, m_bins);
  const auto nb = static_cast<std::size_t>(bins.bins);
  std::vector<double> col(nb, 0.0), steps(nb, 0.0), kt(nb, 0.0), w(nb, 0.0), theta(nb, 0.0), eps(nb, 0.0),
      kt_sub(nb, 0.0);
  for (std::size_t c = 0; c < cells; ++c) {
    const int b = bins.index(mean_eps[c]);
    if (b < 0) continue;
    const auto k = static_cast<std::size_t>(b);
    col[k] += m_collisions[c];
    steps[k] += m_steps[c];
    kt[k] += m_kt[c];
    kt_sub[k] += m_kt_sub[c];
    w[k] += m_weight[c];
    theta[k] += m_theta[c];
    eps[k] += m_weight[c] * mean_eps[c];
  }
  Column ce{"solids_fraction", "1", {}}, cd{"dsmc_rate", "1/s", {}}, ck{"kt_rate", "1/s", {}},
      cs{"kt_rate_at_mean", "1/s", {}}, cr{"ratio", "1", {}}, ct{"theta", "m^2/s^2", {}}, cc{"collisions", "count", {}},
      cks{"kt_rate_subcell", "1/s", {}}, crs{"ratio_subcell", "1", {}};
  for (std::size_t k = 0; k < nb; ++k) {
    if (w[k] <= 0.0) continue;
    const double e = eps[k] / w[k], th = theta[k] / w[k];
    const double dsmc = have_dt && steps[k] > 0.0 ? 2.0 * col[k] / (steps[k] * dt) : std::nan("");
    const double ktk = kt[k] / w[k];
    ce.values.push_back(e);
    cd.values.push_back(dsmc);
    ck.values.push_back(ktk);
    cs.values.push_back(collisionRatePerParticle(e, m_diameter, th));  // the seed's way (Fig. 10)
    cr.values.push_back(ktk > 0.0 ? dsmc / ktk : std::nan(""));
    ct.values.push_back(th);
    cc.values.push_back(col[k]);
    if (m_have_sub) {
      const double kts = kt_sub[k] / w[k];
      cks.values.push_back(kts);
      crs.values.push_back(kts > 0.0 ? dsmc / kts : std::nan(""));
    }
  }
  std::vector<Column> columns{ce, cd, ck, cs, cr, ct, cc};
  if (m_have_sub) {
    columns.push_back(cks);
    columns.push_back(crs);
  }
  out.table("collisions/by_mean_concentration", columns);
  double all_col = 0.0, all_steps = 0.0, all_kt = 0.0, all_w = 0.0, all_kt_sub = 0.0;
  for (std::size_t k = 0; k < nb; ++k) {
    all_col += col[k];
    all_steps += steps[k];
    all_kt += kt[k];
    all_w += w[k];
    all_kt_sub += kt_sub[k];
  }
  if (m_have_sub) out.summary(name(), "kt_rate_per_particle_subcell", all_w > 0 ? all_kt_sub / all_w : std::nan(""));
  out.summary(name(), "dsmc_rate_per_particle", have_dt && all_steps > 0 ? 2.0 * all_col / (all_steps * dt) : std::nan(""));
  out.summary(name(), "kt_rate_per_particle", all_w > 0 ? all_kt / all_w : std::nan(""));
  out.summary(name(), "particle_time_step", have_dt ? dt : std::nan(""));
}

}  // namespace riser::postproc
