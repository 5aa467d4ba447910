#pragma once
/// \file Power spectra of probe concentration signals (Welch's method: Hann window,
/// overlapping segments, mean removed per segment; FFTW), and the dominant frequency
/// versus height at each probe column.
///
/// One-sided PSD normalised as a density: P(f_k) = c |X_k|² / (f_s Σ w_n²) with c = 2 except
/// at 0 and Nyquist, so that Σ_k P(f_k) Δf equals the signal variance (Parseval).

#include <memory>
#include <span>
#include <vector>

#include "postproc/Analysis.hpp"

namespace riser::postproc {

struct Spectrum {
  std::vector<double> frequency;  ///< Hz, k f_s / segment
  std::vector<double> psd;        ///< signal units² / Hz
  int segments = 0;
  /// Frequency of the largest PSD value above 0 Hz.
  double dominantFrequency() const;
};

/// Welch estimator for one segment length; the FFTW plan and buffers are made once and
/// reused for every signal.
class WelchEstimator {
 public:
  WelchEstimator(int segment, double overlap);
  ~WelchEstimator();
  WelchEstimator(const WelchEstimator&) = delete;
  WelchEstimator& operator=(const WelchEstimator&) = delete;
  /// PSD of `signal` sampled every `dt` seconds; needs signal.size() >= segment.
  Spectrum estimate(std::span<const double> signal, double dt);
  int segment() const { return m_segment; }

 private:
  struct Plan;
  int m_segment;
  int m_step;
  std::vector<double> m_window;
  std::unique_ptr<Plan> m_plan;
};

/// Segment length for `samples` samples: the largest power of two that gives at least 8
/// half-overlapping segments (at least 16 samples, at most `samples`).
int automaticSegment(std::size_t samples);

class SpectrumAnalysis : public Analysis {
 public:
  explicit SpectrumAnalysis(const PostOptions& options) : m_options(options.spectra) {}
  std::string name() const override { return "spectra"; }
  std::vector<Field> fields() const override { return {Field::SolidsFraction}; }
  void begin(int pass, const RunInfo& info) override;
  void frame(int pass, const FieldFrame& frame) override;
  void finish(const RunInfo& info, PostOutput& out) override;

 private:
  SpectrumOptions m_options;
  std::vector<std::size_t> m_cells;  ///< probe-major: column p, rows 0..ny-1
  std::vector<double> m_signals;     ///< [frame][signal]
};

}  // namespace riser::postproc
