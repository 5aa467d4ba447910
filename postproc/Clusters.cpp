#include "postproc/Clusters.hpp"

#include <algorithm>
#include <cmath>

namespace riser::postproc {

ClusterFinder::ClusterFinder(const core::Grid& grid, double density) : m_grid(grid), m_density(density) {}

const std::vector<Cluster>& ClusterFinder::find(std::span<const double> eps, const ClusterCriterion& k,
                                                std::span<const double> u, std::span<const double> v,
                                                std::span<const double> theta) {
  const int nx = m_grid.nx, ny = m_grid.ny;
  m_labels.assign(eps.size(), -2);  // −2: not visited
  m_clusters.clear();
  auto above = [&](std::size_t c) { return eps[c] > (k.local_threshold.empty() ? k.threshold : k.local_threshold[c]); };
  const double cell_area = m_grid.cellArea();
  for (std::size_t seed = 0; seed < eps.size(); ++seed) {
    if (m_labels[seed] != -2) continue;
    if (!above(seed)) { m_labels[seed] = -1; continue; }
    // Flood fill over the 8 neighbours (seed 001: connected regions).
    const int label = static_cast<int>(m_clusters.size());
    m_members.clear();
    m_stack.assign(1, static_cast<int>(seed));
    m_labels[seed] = label;
    while (!m_stack.empty()) {
      const int c = m_stack.back();
      m_stack.pop_back();
      m_members.push_back(c);
      const int i = c % nx, j = c / nx;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if ((di == 0 && dj == 0) || a < 0 || a >= nx || b < 0 || b >= ny) continue;
          const std::size_t n = m_grid.index(a, b);
          if (m_labels[n] != -2) continue;
          if (above(n)) { m_labels[n] = label; m_stack.push_back(static_cast<int>(n)); }
          else m_labels[n] = -1;
        }
      }
    }
    Cluster c;
    measure(eps, u, v, theta, c);
    const bool has_core = k.core_threshold <= 0.0 ||
        std::any_of(m_members.begin(), m_members.end(), [&](int m) { return eps[static_cast<std::size_t>(m)] > k.core_threshold; });
    if (has_core && c.cells * cell_area >= k.min_area * (1.0 - 1e-12)) {
      m_clusters.push_back(c);
    } else {
      for (int m : m_members) m_labels[static_cast<std::size_t>(m)] = -1;  // rejected: give the label back
    }
  }
  return m_clusters;
}

void ClusterFinder::measure(std::span<const double> eps, std::span<const double> u, std::span<const double> v,
                            std::span<const double> theta, Cluster& c) const {
  const double dx = m_grid.dx, dy = m_grid.dy;
  const int nx = m_grid.nx;
  c.cells = static_cast<int>(m_members.size());
  c.area = c.cells * dx * dy;
  double se = 0.0, sx = 0.0, sy = 0.0, gx = 0.0, gy = 0.0, gxx = 0.0, gyy = 0.0, gxy = 0.0;
  for (int m : m_members) {
    const auto cell = static_cast<std::size_t>(m);
    const double x = m_grid.xCentre(m % nx), y = m_grid.yCentre(m / nx), e = eps[cell];
    se += e;
    sx += e * x;
    sy += e * y;
    gx += x;
    gy += y;
    if (!u.empty()) { c.u += e * u[cell]; c.v += e * v[cell]; }
    if (!theta.empty()) c.theta += e * theta[cell];
  }
  const double n = c.cells;
  c.holdup = se / n;  // seed 001 sec. 4.3.2: Σ φ_s / N_occupied
  c.mass = m_density * se * m_grid.cellVolume();
  c.x = sx / se;
  c.y = sy / se;
  if (se > 0.0) { c.u /= se; c.v /= se; c.theta /= se; }
  // Second central moments of the region's shape (unweighted, like regionprops), each cell
  // a uniform rectangle: its own moments dx²/12 and dy²/12 are added.
  gx /= n;
  gy /= n;
  for (int m : m_members) {
    const double x = m_grid.xCentre(m % nx) - gx, y = m_grid.yCentre(m / nx) - gy;
    gxx += x * x;
    gyy += y * y;
    gxy += x * y;
  }
  gxx = gxx / n + dx * dx / 12.0;
  gyy = gyy / n + dy * dy / 12.0;
  gxy /= n;
  // Eigenvalues of the covariance; a filled ellipse of semi-axis a has variance a²/4 along it.
  const double mid = 0.5 * (gxx + gyy), rad = std::sqrt(0.25 * (gxx - gyy) * (gxx - gyy) + gxy * gxy);
  c.major = 4.0 * std::sqrt(mid + rad);
  c.minor = 4.0 * std::sqrt(std::max(0.0, mid - rad));
  c.aspect_ratio = c.minor > 0.0 ? c.major / c.minor : 0.0;
}

void ClusterAnalysis::begin(int pass, const RunInfo& info) {
  const std::size_t cells = info.grid().cells();
  if (pass == 0) {
    m_finder = std::make_unique<ClusterFinder>(info.grid(), info.run.particles().density);
    m_moments.assign(cells, RunningMoments{});
    m_all.clear();
    m_time.clear();
    m_frames = 0;
  }
  if (pass == 1) {
    m_threshold.resize(cells);
    for (std::size_t c = 0; c < cells; ++c) {
      m_threshold[c] = m_moments[c].mean + m_options.sigma_factor * std::sqrt(m_moments[c].variance());  // seed 003
    }
  }
}

void ClusterAnalysis::frame(int pass, const FieldFrame& f) {
  const auto eps = f[Field::SolidsFraction];
  const bool statistical = m_options.criterion == "statistical";
  if (statistical && pass == 0) {
    for (std::size_t c = 0; c < eps.size(); ++c) m_moments[c].add(eps[c]);
    return;
  }
  ClusterCriterion k;
  k.min_area = m_options.min_area;
  if (statistical) {
    k.local_threshold = m_threshold;
  } else {
    k.threshold = m_options.threshold;
    k.core_threshold = m_options.core_threshold;
  }
  const auto& found = m_finder->find(eps, k, f[Field::SolidsVelocityX], f[Field::SolidsVelocityY], f[Field::GranularTemperature]);
  m_all.insert(m_all.end(), found.begin(), found.end());
  m_time.insert(m_time.end(), found.size(), f.time);
  ++m_frames;
}

void ClusterAnalysis::finish(const RunInfo& info, PostOutput& out) {
  const core::Grid& g = info.grid();
  std::vector<Column> cols{{"time", "s", m_time}, {"area", "m^2", {}}, {"holdup", "1", {}}, {"mass", "kg", {}},
                           {"x", "m", {}}, {"y", "m", {}}, {"aspect_ratio", "1", {}}, {"u", "m/s", {}},
                           {"v", "m/s", {}}, {"theta", "m^2/s^2", {}}};
  for (const Cluster& c : m_all) {
    for (auto [k, x] : {std::pair{1, c.area}, {2, c.holdup}, {3, c.mass}, {4, c.x}, {5, c.y}, {6, c.aspect_ratio},
                        {7, c.u}, {8, c.v}, {9, c.theta}}) cols[static_cast<std::size_t>(k)].values.push_back(x);
  }
  out.table("clusters/list", cols);

  // Clusters per frame binned by centroid across the width (seed 001 Fig. 6, seed 003 Fig. 7).
  const auto nb = static_cast<std::size_t>(m_options.width_bins);
  Column xb{"x_over_w", "1", {}}, per{"clusters_per_frame", "1", std::vector<double>(nb, 0.0)};
  for (std::size_t b = 0; b < nb; ++b) xb.values.push_back((b + 0.5) / static_cast<double>(nb));
  for (const Cluster& c : m_all) {
    const auto b = std::min(nb - 1, static_cast<std::size_t>(std::max(0.0, c.x / g.width) * static_cast<double>(nb)));
    per.values[b] += 1.0 / static_cast<double>(std::max<long>(1, m_frames));
  }
  out.table("clusters/per_frame_across_width", {xb, per});

  // Area PDF on logarithmic bins (seed 001 Fig. 9).
  std::vector<double> areas = cols[1].values;
  const LogBins bins = logBinsFor(areas, m_options.area_bins);
  const std::vector<double> edges = bins.edges();
  Column ac{"area", "m^2", bins.centres()}, pdf{"pdf", "1/m^2", std::vector<double>(static_cast<std::size_t>(bins.bins), 0.0)};
  for (double a : areas) {
    const int b = bins.index(a);
    if (b >= 0) pdf.values[static_cast<std::size_t>(b)] += 1.0;
  }
  for (std::size_t b = 0; b < pdf.values.size(); ++b) {
    pdf.values[b] /= std::max<double>(1.0, static_cast<double>(areas.size())) * (edges[b + 1] - edges[b]);
  }
  out.table("clusters/area_pdf", {ac, pdf});

  double mean_area = 0.0, mean_ar = 0.0;
  for (const Cluster& c : m_all) { mean_area += c.area; mean_ar += c.aspect_ratio; }
  const double n = static_cast<double>(m_all.size());
  out.summary(name(), "criterion", m_options.criterion);
  out.summary(name(), "clusters_per_frame", m_frames ? n / static_cast<double>(m_frames) : 0.0);
  out.summary(name(), "mean_area_m2", n > 0 ? mean_area / n : 0.0);
  out.summary(name(), "mean_aspect_ratio", n > 0 ? mean_ar / n : 0.0);
}

}  // namespace riser::postproc
