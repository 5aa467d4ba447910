#include "postproc/Spectra.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Constants.hpp"

namespace riser::postproc {

struct WelchEstimator::Plan {
  double* in = nullptr;
  fftw_complex* out = nullptr;
  fftw_plan plan = nullptr;
  explicit Plan(int n) {
    in = fftw_alloc_real(static_cast<std::size_t>(n));
    out = fftw_alloc_complex(static_cast<std::size_t>(n / 2 + 1));
    plan = fftw_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE);
  }
  ~Plan() {
    fftw_destroy_plan(plan);
    fftw_free(in);
    fftw_free(out);
  }
};

double Spectrum::dominantFrequency() const {
  if (psd.size() < 2) return 0.0;
  const auto it = std::max_element(psd.begin() + 1, psd.end());
  return frequency[static_cast<std::size_t>(it - psd.begin())];
}

int automaticSegment(std::size_t samples) {
  // K half-overlapping segments of length L need (K + 1) L / 2 samples: L <= 2 N / 9 for K = 8.
  int l = 16;
  while (static_cast<std::size_t>(2 * l) * 9 <= 2 * samples) l *= 2;
  return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(l), samples));
}

WelchEstimator::WelchEstimator(int segment, double overlap)
    : m_segment(segment), m_step(std::max(1, static_cast<int>(std::lround(segment * (1.0 - overlap))))),
      m_window(static_cast<std::size_t>(segment)) {
  if (segment < 4) throw std::invalid_argument("Welch segment must have at least 4 samples");
  // Periodic Hann window (Harris 1978), the usual choice for Welch averaging.
  for (int n = 0; n < segment; ++n) {
    m_window[static_cast<std::size_t>(n)] = 0.5 - 0.5 * std::cos(2.0 * core::PI * n / segment);
  }
  m_plan = std::make_unique<Plan>(segment);
}

WelchEstimator::~WelchEstimator() = default;

Spectrum WelchEstimator::estimate(std::span<const double> x, double dt) {
  const auto n = static_cast<std::size_t>(m_segment);
  if (x.size() < n) throw std::invalid_argument("signal shorter than one Welch segment");
  const std::size_t bins = n / 2 + 1;
  Spectrum s;
  s.psd.assign(bins, 0.0);
  s.frequency.resize(bins);
  const double fs = 1.0 / dt;
  for (std::size_t k = 0; k < bins; ++k) s.frequency[k] = static_cast<double>(k) * fs / static_cast<double>(n);
  double w2 = 0.0;
  for (double w : m_window) w2 += w * w;
  for (std::size_t start = 0; start + n <= x.size(); start += static_cast<std::size_t>(m_step)) {
    double mean = 0.0;
    for (std::size_t k = 0; k < n; ++k) mean += x[start + k];
    mean /= static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k) m_plan->in[k] = (x[start + k] - mean) * m_window[k];
    fftw_execute(m_plan->plan);
    for (std::size_t k = 0; k < bins; ++k) {
      const double re = m_plan->out[k][0], im = m_plan->out[k][1];
      const bool edge = k == 0 || (n % 2 == 0 && k == bins - 1);
      s.psd[k] += (edge ? 1.0 : 2.0) * (re * re + im * im) / (fs * w2);
    }
    ++s.segments;
  }
  for (double& p : s.psd) p /= s.segments;
  return s;
}

void SpectrumAnalysis::begin(int /*pass*/, const RunInfo& info) {
  m_cells.clear();
  for (int i : info.probe_columns) {
    for (int j = 0; j < info.grid().ny; ++j) m_cells.push_back(info.grid().index(i, j));
  }
  m_signals.clear();
  m_signals.reserve(info.times.size() * m_cells.size());
}

void SpectrumAnalysis::frame(int /*pass*/, const FieldFrame& f) {
  const auto eps = f[Field::SolidsFraction];
  for (std::size_t c : m_cells) m_signals.push_back(eps[c]);
}

void SpectrumAnalysis::finish(const RunInfo& info, PostOutput& out) {
  const std::size_t frames = info.times.size();
  // Welch needs uniform sampling: use the mean spacing and report how far the frames stray from it.
  const double dt = (info.times.back() - info.times.front()) / static_cast<double>(frames - 1);
  double stray = 0.0;
  for (std::size_t k = 1; k < frames; ++k) stray = std::max(stray, std::abs(info.times[k] - info.times[k - 1] - dt));
  out.summary(name(), "sample_interval_s", dt);
  out.summary(name(), "max_sample_jitter_s", stray);
  const int segment = m_options.segment > 0 ? std::min<int>(m_options.segment, static_cast<int>(frames)) : automaticSegment(frames);
  if (frames < 16 || segment < 4) {
    out.summary(name(), "note", "too few frames for spectra");
    return;
  }
  WelchEstimator welch(segment, m_options.overlap);
  const core::Grid& g = info.grid();
  const std::size_t n = m_cells.size();
  std::vector<double> signal(frames);
  for (std::size_t p = 0; p < info.probe_columns.size(); ++p) {
    Column y{"y", "m", {}}, fd{"dominant_frequency", "Hz", {}};
    std::vector<double> map;
    std::vector<double> freq;
    for (int j = 0; j < g.ny; ++j) {
      const std::size_t t = p * static_cast<std::size_t>(g.ny) + static_cast<std::size_t>(j);
      for (std::size_t k = 0; k < frames; ++k) signal[k] = m_signals[k * n + t];
      const Spectrum s = welch.estimate(signal, dt);
      y.values.push_back(info.run.y()[static_cast<std::size_t>(j)]);
      fd.values.push_back(s.dominantFrequency());
      map.insert(map.end(), s.psd.begin(), s.psd.end());
      freq = s.frequency;
    }
    const std::string tag = "spectra/probe_" + std::to_string(p);
    out.table(tag + "/dominant", {y, fd});
    out.array(tag + "/psd_map", map, {static_cast<hsize_t>(g.ny), freq.size()}, "1/Hz");
    out.array(tag + "/frequency", freq, {freq.size()}, "Hz");
    out.attribute(tag, "r_over_d", info.options.probe_r_over_d[p]);
    out.attribute(tag, "segment", static_cast<double>(segment));
  }
}

}  // namespace riser::postproc
