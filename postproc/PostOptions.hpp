#pragma once
/// \file Options of `riser post`: the `postproc:` YAML section, or plain fields set by the
/// command line or a test. SI units throughout (heights in m, thresholds as fractions).

#include <limits>
#include <string>
#include <vector>

#include "core/Config.hpp"

namespace riser::postproc {

/// Spatial cluster detection on field frames (seed 001 sec. 3.1; seed 003 "Cluster Detection").
struct ClusterOptions {
  /// "absolute": ε_s > threshold everywhere in the region, at least one cell > core_threshold
  /// (seed 001); "statistical": ε_s > ⟨ε_s⟩_cell + sigma_factor σ_cell (seed 003, Sharma).
  std::string criterion = "absolute";
  double threshold = 0.2;        ///< absolute criterion: region threshold (1)
  double core_threshold = 0.4;   ///< absolute criterion: dense-core threshold (1)
  double sigma_factor = 2.0;     ///< statistical criterion: n in ⟨ε_s⟩ + nσ
  double min_area = 0.0;         ///< m², smallest projected area kept
  int width_bins = 10;           ///< bins of the centroid across the width (cluster count per frame)
  int area_bins = 20;            ///< logarithmic bins of the area PDF
  static ClusterOptions fromYaml(const core::Node& node);
};

/// Welch power spectra of probe signals (FFTW).
struct SpectrumOptions {
  int segment = 0;       ///< samples per Welch segment; 0: largest power of 2 giving >= 8 segments
  double overlap = 0.5;  ///< fractional overlap of segments
  static SpectrumOptions fromYaml(const core::Node& node);
};

/// Histograms and concentration binning of velocity statistics.
struct VelocityOptions {
  int histogram_bins = 40;       ///< bins of the velocity histograms (Figs. 6–7)
  int concentration_bins = 20;   ///< logarithmic bins of ε_s for Figs. 8–10
  double band = 0.0;             ///< m, half-width of the lateral band around a probe; 0: one cell
  static VelocityOptions fromYaml(const core::Node& node);
};

/// Everything `runPost` needs. Defaults follow seed 000 sec. 2.4/3.1.
struct PostOptions {
  /// n of the agglomerate criterion ⟨ε_s⟩ + nσ (seed 000 sec. 3.1: n = 1).
  double sigma_factor = 1.0;
  /// Averaging window [window_start, window_end] in s; NaN means: the last
  /// `window_fraction` of the available time (seed 000: last 6 of 10 s).
  double window_start = std::numeric_limits<double>::quiet_NaN();
  double window_end = std::numeric_limits<double>::quiet_NaN();
  double window_fraction = 0.6;
  /// Lateral probe positions r/D measured from the axis toward the right wall
  /// (seed 000 Fig. 3: centre 0.025, wall 0.475).
  std::vector<double> probe_r_over_d{0.025, 0.475};
  /// Heights (m) of lateral profiles and probe traces; empty: y/H = 0.1, 0.3, 0.5, 0.7, 0.9.
  std::vector<double> profile_heights;
  /// Analyses to run, by name (see analyses()); empty: all.
  std::vector<std::string> analyses;
  bool figures = true;                   ///< call plot.py to draw PNG figures
  std::string python = "/usr/bin/python3";  ///< interpreter for plot.py
  std::string plot_script;               ///< path of plot.py; empty: the one in the source tree
  ClusterOptions clusters;
  SpectrumOptions spectra;
  VelocityOptions velocity;

  /// Reads the `postproc:` section (absent keys keep the defaults above).
  static PostOptions fromYaml(const core::Node& node);
};

}  // namespace riser::postproc
