#pragma once
/// \file Time-averaged fields over the window (seed 000 Figs. 3–5): maps of ⟨ε_s⟩ and of
/// the solids-mass-weighted (Favre) velocities ⟨ε_s v⟩/⟨ε_s⟩, lateral profiles at chosen
/// heights, the width-averaged axial profile, and instantaneous ε_s traces at the probes.
///
/// Six evenly spaced ε_s frames are kept as snapshots (seed 000 Fig. 2).
///
/// Favre averaging is used because the cell velocity is a parcel mean that is 0 in empty
/// cells: a plain time mean would mix "no parcels" with "parcels at rest".

#include <vector>

#include "postproc/Analysis.hpp"

namespace riser::postproc {

/// Accumulates time means of one cell field set; reused by tests.
struct TimeAverages {
  std::vector<double> eps, eps_u, eps_v;  ///< Σ ε_s, Σ ε_s u_x, Σ ε_s u_y per cell
  long frames = 0;
  void reset(std::size_t cells);
  /// Adds one frame (all spans of the same length).
  void add(std::span<const double> eps_s, std::span<const double> ux, std::span<const double> uy);
  double meanFraction(std::size_t c) const { return frames ? eps[c] / static_cast<double>(frames) : 0.0; }
  /// Favre mean ⟨ε_s u⟩/⟨ε_s⟩ (0 where the cell never held solids).
  double favreX(std::size_t c) const { return eps[c] > 0.0 ? eps_u[c] / eps[c] : 0.0; }
  double favreY(std::size_t c) const { return eps[c] > 0.0 ? eps_v[c] / eps[c] : 0.0; }
};

class ProfileAnalysis : public Analysis {
 public:
  explicit ProfileAnalysis(const PostOptions& /*options*/) {}
  std::string name() const override { return "profiles"; }
  std::vector<Field> fields() const override {
    return {Field::SolidsFraction, Field::SolidsVelocityX, Field::SolidsVelocityY};
  }
  void begin(int pass, const RunInfo& info) override;
  void frame(int pass, const FieldFrame& frame) override;
  void finish(const RunInfo& info, PostOutput& out) override;

 private:
  TimeAverages m_avg;
  std::vector<std::size_t> m_trace_cells;  ///< probe column x profile row, probe-major
  std::vector<double> m_traces;            ///< [frame][trace]
  std::vector<std::size_t> m_snapshot_frames;  ///< window frames kept as ε_s snapshots (Fig. 2)
  std::vector<double> m_snapshots, m_snapshot_times;
};

}  // namespace riser::postproc
