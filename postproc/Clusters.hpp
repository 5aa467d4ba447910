#pragma once
/// \file Spatial clusters on field frames (seed 001 sec. 3.1 and 4.3; seed 003): connected
/// regions (8-connectivity) of cells above a threshold, either absolute (ε_s > 0.2 everywhere,
/// a dense core with one cell > 0.4, area >= 60 mm²: seed 001) or statistical (ε_s above the
/// local ⟨ε_s⟩ + nσ, with a minimum size: seed 003 / Sharma et al.).
///
/// Per cluster: projected area (cells · dx dy), internal mean holdup Σε/N (seed 001 4.3.2),
/// mass ρ_s Σ ε dx dy depth, ε-weighted centroid, aspect ratio of the ellipse with the same
/// second moments as the region (MATLAB regionprops, seed 001 4.3.4), ε-weighted velocity
/// (seed 001 4.3.5) and ε-weighted granular temperature (seed 001 4.3.6).

#include <span>
#include <vector>

#include "core/Grid.hpp"
#include "postproc/Agglomerates.hpp"
#include "postproc/Analysis.hpp"
#include "postproc/Statistics.hpp"

namespace riser::postproc {

struct Cluster {
  int cells = 0;
  double area = 0.0;         ///< m²
  double holdup = 0.0;       ///< mean ε_s over its cells
  double mass = 0.0;         ///< kg (pseudo-3D slab of the grid's depth)
  double x = 0.0, y = 0.0;   ///< ε-weighted centroid (m)
  double major = 0.0, minor = 0.0;  ///< full axes of the equivalent ellipse (m)
  double aspect_ratio = 1.0;        ///< major / minor
  double u = 0.0, v = 0.0;   ///< ε-weighted velocity (m/s)
  double theta = 0.0;        ///< ε-weighted granular temperature (m²/s²)
};

/// What makes a cell part of a cluster and which regions count.
struct ClusterCriterion {
  double threshold = 0.2;                 ///< used where `local_threshold` is empty
  std::span<const double> local_threshold;  ///< per-cell threshold (statistical criterion)
  double core_threshold = 0.0;            ///< a region needs one cell above this (0: none)
  double min_area = 0.0;                  ///< m²
};

/// Labels clusters on one frame; keeps its buffers, so repeated calls allocate nothing
/// once the largest frame has been seen.
class ClusterFinder {
 public:
  explicit ClusterFinder(const core::Grid& grid, double density);
  /// Clusters of `eps`; `u`, `v`, `theta` may be empty (then those properties are 0).
  const std::vector<Cluster>& find(std::span<const double> eps, const ClusterCriterion& criterion,
                                   std::span<const double> u = {}, std::span<const double> v = {},
                                   std::span<const double> theta = {});
  /// Label of each cell from the last find(): −1 outside clusters, else the cluster index.
  const std::vector<int>& labels() const { return m_labels; }

 private:
  void measure(std::span<const double> eps, std::span<const double> u, std::span<const double> v,
               std::span<const double> theta, Cluster& c) const;
  core::Grid m_grid;
  double m_density;
  std::vector<int> m_labels, m_stack, m_members;
  std::vector<Cluster> m_clusters;
};

class ClusterAnalysis : public Analysis {
 public:
  explicit ClusterAnalysis(const PostOptions& options) : m_options(options.clusters) {}
  std::string name() const override { return "clusters"; }
  std::vector<Field> fields() const override {
    return {Field::SolidsFraction, Field::SolidsVelocityX, Field::SolidsVelocityY, Field::GranularTemperature};
  }
  int passes() const override { return m_options.criterion == "statistical" ? 2 : 1; }
  void begin(int pass, const RunInfo& info) override;
  void frame(int pass, const FieldFrame& frame) override;
  void finish(const RunInfo& info, PostOutput& out) override;

 private:
  ClusterOptions m_options;
  std::unique_ptr<ClusterFinder> m_finder;
  std::vector<RunningMoments> m_moments;
  std::vector<double> m_threshold;
  std::vector<Cluster> m_all;
  std::vector<double> m_time;  ///< frame time of each cluster in m_all
  long m_frames = 0;
};

}  // namespace riser::postproc
