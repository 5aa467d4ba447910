#include "postproc/Profiles.hpp"

#include <algorithm>

namespace riser::postproc {

void TimeAverages::reset(std::size_t cells) {
  eps.assign(cells, 0.0);
  eps_u.assign(cells, 0.0);
  eps_v.assign(cells, 0.0);
  frames = 0;
}

void TimeAverages::add(std::span<const double> eps_s, std::span<const double> ux, std::span<const double> uy) {
  for (std::size_t c = 0; c < eps_s.size(); ++c) {
    eps[c] += eps_s[c];
    eps_u[c] += eps_s[c] * ux[c];
    eps_v[c] += eps_s[c] * uy[c];
  }
  ++frames;
}

void ProfileAnalysis::begin(int /*pass*/, const RunInfo& info) {
  m_avg.reset(info.grid().cells());
  m_trace_cells.clear();
  for (int i : info.probe_columns) {
    for (int j : info.profile_rows) m_trace_cells.push_back(info.grid().index(i, j));
  }
  m_traces.clear();
  m_traces.reserve(info.times.size() * m_trace_cells.size());
  const std::size_t frames = info.times.size(), kept = std::min<std::size_t>(6, frames);
  m_snapshot_frames.clear();
  for (std::size_t k = 0; k < kept; ++k) m_snapshot_frames.push_back(kept > 1 ? k * (frames - 1) / (kept - 1) : 0);
  m_snapshots.clear();
  m_snapshot_times.clear();
}

void ProfileAnalysis::frame(int /*pass*/, const FieldFrame& frame) {
  const auto eps = frame[Field::SolidsFraction];
  m_avg.add(eps, frame[Field::SolidsVelocityX], frame[Field::SolidsVelocityY]);
  for (std::size_t c : m_trace_cells) m_traces.push_back(eps[c]);
  if (std::find(m_snapshot_frames.begin(), m_snapshot_frames.end(), frame.index) != m_snapshot_frames.end()) {
    m_snapshots.insert(m_snapshots.end(), eps.begin(), eps.end());
    m_snapshot_times.push_back(frame.time);
  }
}

void ProfileAnalysis::finish(const RunInfo& info, PostOutput& out) {
  const core::Grid& g = info.grid();
  const std::size_t cells = g.cells();
  std::vector<double> eps(cells), ux(cells), uy(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    eps[c] = m_avg.meanFraction(c);
    ux[c] = m_avg.favreX(c);
    uy[c] = m_avg.favreY(c);
  }
  const std::vector<hsize_t> dims{static_cast<hsize_t>(g.ny), static_cast<hsize_t>(g.nx)};
  out.array("profiles/solids_fraction_map", eps, dims, "1");
  out.array("profiles/solids_velocity_x_map", ux, dims, "m/s");
  out.array("profiles/solids_velocity_y_map", uy, dims, "m/s");
  out.array("profiles/snapshots", m_snapshots, {m_snapshot_times.size(), dims[0], dims[1]}, "1");
  out.array("profiles/snapshot_times", m_snapshot_times, {m_snapshot_times.size()}, "s");

  // Lateral profiles at each height (seed 000 Figs. 4–5).
  for (std::size_t h = 0; h < info.profile_rows.size(); ++h) {
    const int j = info.profile_rows[h];
    Column x{"x_over_w", "1", {}}, e{"solids_fraction", "1", {}}, vx{"solids_velocity_x", "m/s", {}},
        vy{"solids_velocity_y", "m/s", {}};
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = g.index(i, j);
      x.values.push_back(info.run.x()[static_cast<std::size_t>(i)] / g.width);
      e.values.push_back(eps[c]);
      vx.values.push_back(ux[c]);
      vy.values.push_back(uy[c]);
    }
    const std::string tag = "profiles/lateral_" + std::to_string(h);
    out.table(tag, {x, e, vx, vy});
    out.attribute(tag, "height", info.run.y()[static_cast<std::size_t>(j)]);
  }

  // Width-averaged axial profile (seed 000 Fig. 15 style); also the cross-section holdup.
  Column y{"y", "m", {}}, e{"solids_fraction", "1", {}};
  double total = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    double s = 0.0;
    for (int i = 0; i < g.nx; ++i) s += eps[g.index(i, j)];
    y.values.push_back(info.run.y()[static_cast<std::size_t>(j)]);
    e.values.push_back(s / g.nx);
    total += s;
  }
  out.table("profiles/axial", {y, e});
  out.summary(name(), "mean_solids_fraction", total / static_cast<double>(cells));

  // Instantaneous traces at the probes (seed 000 Fig. 3).
  std::vector<Column> traces{Column{"time", "s", info.times}};
  const std::size_t n = m_trace_cells.size();
  for (std::size_t t = 0; t < n; ++t) {
    const std::size_t p = t / info.profile_rows.size(), h = t % info.profile_rows.size();
    Column c{"probe" + std::to_string(p) + "_height" + std::to_string(h), "1", {}};
    for (std::size_t k = 0; k < info.times.size(); ++k) c.values.push_back(m_traces[k * n + t]);
    traces.push_back(std::move(c));
  }
  out.table("profiles/traces", traces);
  std::vector<double> r_over_d = info.options.probe_r_over_d;
  out.array("profiles/probe_r_over_d", r_over_d, {r_over_d.size()}, "1");
  std::vector<double> heights;
  for (int j : info.profile_rows) heights.push_back(info.run.y()[static_cast<std::size_t>(j)]);
  out.array("profiles/probe_heights", heights, {heights.size()}, "m");
}

}  // namespace riser::postproc
