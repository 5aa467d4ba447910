#include "postproc/PostOptions.hpp"

#include "postproc/Analysis.hpp"

namespace riser::postproc {

using core::Range;

ClusterOptions ClusterOptions::fromYaml(const core::Node& node) {
  ClusterOptions o;
  o.criterion = node.choice("criterion", {"absolute", "statistical"}, o.criterion,
                            "absolute thresholds (seed 001) or local mean + n sigma (seed 003)");
  o.threshold = node.number("threshold", o.threshold, Range::closed(0.0, 1.0),
                            "solids fraction above which a cell belongs to a cluster (absolute)");
  o.core_threshold = node.number("core_threshold", o.core_threshold, Range::closed(0.0, 1.0),
                                 "a cluster needs one cell above this solids fraction (absolute)");
  o.sigma_factor = node.number("sigma_factor", o.sigma_factor, Range::nonNegative(),
                               "n of <eps_s> + n sigma (statistical)");
  o.min_area = node.quantity("min_area", "m^2", o.min_area, Range::nonNegative(),
                             "smallest projected cluster area (seed 001: 60 mm^2)");
  o.width_bins = static_cast<int>(node.integer("width_bins", o.width_bins, Range::closed(1, 10000),
                                               "bins of the cluster centroid across the width"));
  o.area_bins = static_cast<int>(node.integer("area_bins", o.area_bins, Range::closed(1, 10000),
                                              "logarithmic bins of the cluster area PDF"));
  return o;
}

SpectrumOptions SpectrumOptions::fromYaml(const core::Node& node) {
  SpectrumOptions o;
  o.segment = static_cast<int>(node.integer("segment", o.segment, Range::closed(0, 1 << 24),
                                            "samples per Welch segment (0: automatic)"));
  o.overlap = node.number("overlap", o.overlap, Range{0.0, 1.0, false, true},
                          "fractional overlap of Welch segments");
  return o;
}

VelocityOptions VelocityOptions::fromYaml(const core::Node& node) {
  VelocityOptions o;
  o.histogram_bins = static_cast<int>(node.integer("histogram_bins", o.histogram_bins,
                                                   Range::closed(2, 100000), "bins of velocity histograms"));
  o.concentration_bins = static_cast<int>(node.integer("concentration_bins", o.concentration_bins,
                                                       Range::closed(1, 100000),
                                                       "logarithmic solids-fraction bins (Figs. 8-10)"));
  o.band = node.quantity("band", "m", o.band, Range::nonNegative(),
                         "half-width of the lateral band of parcels around a probe (0: its cell)");
  return o;
}

PostOptions PostOptions::fromYaml(const core::Node& node) {
  PostOptions o;
  o.sigma_factor = node.number("sigma_factor", o.sigma_factor, Range::nonNegative(),
                               "n of the agglomerate criterion <eps_s> + n sigma (seed 000 sec. 3.1)");
  if (node.has("window")) {
    const std::vector<double> w = node.quantities("window", "s", {}, Range::nonNegative(),
                                                  "averaging window [t0, t1]");
    if (w.size() != 2 || !(w[1] > w[0])) node.fail("window", "expected [t0, t1] with t1 > t0");
    o.window_start = w[0];
    o.window_end = w[1];
  }
  o.window_fraction = node.number("window_fraction", o.window_fraction, Range{0.0, 1.0, true, false},
                                  "default window: this last fraction of the run (seed 000: 0.6)");
  o.probe_r_over_d = node.numbers("probes", o.probe_r_over_d, Range::closed(0.0, 0.5),
                                  "lateral probe positions r/D from the axis (seed 000 Fig. 3)");
  o.profile_heights =
      node.quantities("profile_heights", "m", o.profile_heights, Range::nonNegative(),
                      "heights of lateral profiles and traces, <= geometry.height (default y/H = 0.1..0.9)");
  if (node.has("analyses")) {
    // A list of names, each checked against the registry here, with the key's line.
    o.analyses.clear();
    const std::string text = node.text("analyses", "", "comma-separated analyses to run (default: all)");
    std::string name;
    for (char c : text + ",") {
      if (c == ',' || c == ' ') {
        if (!name.empty()) o.analyses.push_back(name);
        name.clear();
      } else {
        name += c;
      }
    }
    const AnalysisRegistry& registry = postproc::analyses();  // not the member of the same name
    for (const std::string& n : o.analyses) {
      if (!registry.contains(n)) node.fail("analyses", core::unknownName(n, registry.names()));
    }
  }
  o.figures = node.flag("figures", o.figures, "draw PNG figures with postproc/plot.py");
  o.python = node.text("python", o.python, "python interpreter with matplotlib and h5py");
  o.clusters = ClusterOptions::fromYaml(node.child("clusters"));
  o.spectra = SpectrumOptions::fromYaml(node.child("spectra"));
  o.velocity = VelocityOptions::fromYaml(node.child("velocity"));
  return o;
}

}  // namespace riser::postproc
