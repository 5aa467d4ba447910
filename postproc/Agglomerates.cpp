#include "postproc/Agglomerates.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace riser::postproc {

void CrossingDetector::add(double t, double value) {
  const bool above = value > m_threshold;
  if (!m_started) {
    m_started = true;
    m_first = t;
    m_above = above;
    m_censored = above;  // we did not see this excursion begin
    m_start = t;
  } else if (above && !m_above) {  // up-crossing: t_a
    m_above = true;
    m_censored = false;
    m_start = t;
  } else if (!above && m_above) {  // down-crossing: t_b
    m_above = false;
    if (!m_censored) {
      ++m_events;
      m_total += t - m_start;
      if (m_keep) m_durations.push_back(t - m_start);
    }
    m_censored = false;
  }
  m_last = t;
}

void CrossingDetector::finish(EventStatistics& s) const {
  const double tau = m_last - m_first;
  s.threshold = m_threshold;
  s.events = m_events;
  s.total_duration = m_total;
  s.mean_duration = m_events > 0 ? m_total / static_cast<double>(m_events) : 0.0;  // seed 000 Eq. (20)
  // seed 000 Eq. (21) as printed, τ̄_c/τ, is not a time fraction; Σ τ_ci / τ is (docs/postproc.md).
  s.time_fraction = tau > 0.0 ? m_total / tau : 0.0;
  s.frequency = tau > 0.0 ? static_cast<double>(m_events) / tau : 0.0;
  s.durations = m_durations;
}

EventStatistics detectEvents(std::span<const double> times, std::span<const double> signal, double sigma_factor,
                             bool keep_durations) {
  RunningMoments m;
  for (double v : signal) m.add(v);
  EventStatistics s;
  s.mean = m.mean;
  s.sigma = std::sqrt(m.variance());
  CrossingDetector detector(s.mean + sigma_factor * s.sigma, keep_durations);  // seed 000 sec. 3.1, Fig. 12
  for (std::size_t k = 0; k < signal.size(); ++k) detector.add(times[k], signal[k]);
  detector.finish(s);
  return s;
}

void AgglomerateAnalysis::begin(int pass, const RunInfo& info) {
  const std::size_t cells = info.grid().cells();
  if (pass == 0) {
    m_moments.assign(cells, RunningMoments{});
    return;
  }
  // Probe cells (probe column x profile height) keep their event durations for histograms.
  std::vector<char> keep(cells, 0);
  for (int i : info.probe_columns) {
    for (int j : info.profile_rows) keep[info.grid().index(i, j)] = 1;
  }
  m_detectors.clear();
  m_detectors.reserve(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const double threshold = m_moments[c].mean + m_sigma_factor * std::sqrt(m_moments[c].variance());
    m_detectors.emplace_back(threshold, keep[c] != 0);
  }
}

void AgglomerateAnalysis::frame(int pass, const FieldFrame& frame) {
  // Reads ε_s of every cell; pass 0 updates the moments, pass 1 the crossing state.
  const std::span<const double> eps = frame[Field::SolidsFraction];
  if (pass == 0) {
    for (std::size_t c = 0; c < eps.size(); ++c) m_moments[c].add(eps[c]);
  } else {
    for (std::size_t c = 0; c < eps.size(); ++c) m_detectors[c].add(frame.time, eps[c]);
  }
}

void AgglomerateAnalysis::finish(const RunInfo& info, PostOutput& out) {
  const core::Grid& g = info.grid();
  const std::size_t cells = g.cells();
  std::vector<double> mean(cells), sigma(cells), threshold(cells), events(cells), duration(cells),
      fraction(cells), frequency(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    EventStatistics s;
    m_detectors[c].finish(s);
    mean[c] = m_moments[c].mean;
    sigma[c] = std::sqrt(m_moments[c].variance());
    threshold[c] = s.threshold;
    events[c] = static_cast<double>(s.events);
    duration[c] = s.mean_duration;
    fraction[c] = s.time_fraction;
    frequency[c] = s.frequency;
  }
  const std::vector<hsize_t> dims{static_cast<hsize_t>(g.ny), static_cast<hsize_t>(g.nx)};
  out.array("agglomerates/mean_map", mean, dims, "1");
  out.array("agglomerates/sigma_map", sigma, dims, "1");
  out.array("agglomerates/threshold_map", threshold, dims, "1");
  out.array("agglomerates/events_map", events, dims, "count");
  out.array("agglomerates/mean_duration_map", duration, dims, "s");
  out.array("agglomerates/time_fraction_map", fraction, dims, "1");
  out.array("agglomerates/frequency_map", frequency, dims, "1/s");
  out.attribute("agglomerates", "sigma_factor", m_sigma_factor);

  // Height profiles at each probe column (seed 000 Figs. 13–14).
  for (std::size_t p = 0; p < info.probe_columns.size(); ++p) {
    const int i = info.probe_columns[p];
    Column y{"y", "m", {}}, f{"time_fraction", "1", {}}, l{"frequency", "1/s", {}}, d{"mean_duration", "s", {}},
        n{"events", "count", {}}, th{"threshold", "1", {}};
    for (int j = 0; j < g.ny; ++j) {
      const std::size_t c = g.index(i, j);
      y.values.push_back(info.run.y()[static_cast<std::size_t>(j)]);
      f.values.push_back(fraction[c]);
      l.values.push_back(frequency[c]);
      d.values.push_back(duration[c]);
      n.values.push_back(events[c]);
      th.values.push_back(threshold[c]);
    }
    const std::string tag = "agglomerates/profile_" + std::to_string(p);
    out.table(tag, {y, f, l, d, n, th});
    out.attribute(tag, "r_over_d", info.options.probe_r_over_d[p]);
    double mean_f = 0.0, mean_l = 0.0;
    for (int j = 0; j < g.ny; ++j) { mean_f += f.values[static_cast<std::size_t>(j)]; mean_l += l.values[static_cast<std::size_t>(j)]; }
    const std::string key = "r_over_d_" + std::to_string(info.options.probe_r_over_d[p]).substr(0, 5);
    out.summary(name(), key + "_mean_time_fraction", mean_f / g.ny);
    out.summary(name(), key + "_mean_frequency_hz", mean_l / g.ny);
  }
  out.summary(name(), "sigma_factor", m_sigma_factor);
  writeAgglomerationRate(info, out);
  writeDurations(info, out);
}

// eta = parcels in bonded agglomerates / all parcels (seed 002 "agglomeration rate", seed 004
// N_agg/N_tot), from the run's time series, averaged over the window's samples: the
// bond-graph measure beside the mean + n sigma concentration criterion above.
void AgglomerateAnalysis::writeAgglomerationRate(const RunInfo& info, PostOutput& out) const {
  const std::vector<double> t = info.run.readSeries("time"), eta = info.run.readSeries("agglomerated_fraction");
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < std::min(t.size(), eta.size()); ++k) {
    if (t[k] < info.t0 || t[k] > info.t1) continue;
    sum += eta[k];
    ++n;
  }
  if (n > 0) out.summary(name(), "agglomeration_rate", sum / static_cast<double>(n));
}

void AgglomerateAnalysis::writeDurations(const RunInfo& info, PostOutput& out) const {
  for (std::size_t p = 0; p < info.probe_columns.size(); ++p) {
    for (std::size_t h = 0; h < info.profile_rows.size(); ++h) {
      EventStatistics s;
      m_detectors[info.grid().index(info.probe_columns[p], info.profile_rows[h])].finish(s);
      const std::string tag = "agglomerates/durations_" + std::to_string(p) + "_" + std::to_string(h);
      out.table(tag, {Column{"duration", "s", s.durations}});
      out.attribute(tag, "r_over_d", info.options.probe_r_over_d[p]);
      out.attribute(tag, "height", info.profile_heights[h]);
    }
  }
}

}  // namespace riser::postproc
