#pragma once
/// \file `rough_van_der_waals`: two-scale-roughness "submerged sphere" van der Waals force
/// (seed 004 Eq. 5; LaMarche et al., Chem. Eng. J. 2017 / Rabinovich et al. 2000).

#include <memory>

#include "agglomeration/CohesionForceLaw.hpp"

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

/// Parameters of the rough-surface van der Waals law.
struct RoughVanDerWaalsParams {
  double hamaker = 1.0e-19;          ///< A, J
  double small_radius = 0.0;         ///< r_s, small-scale asperity radius, m
  double small_height = 0.0;         ///< h_s, small-scale asperity height, m
  double large_radius = 0.0;         ///< r_l, large-scale asperity radius, m
  double large_height = 0.0;         ///< h_l, large-scale asperity height, m
  double min_separation = 3.0e-10;   ///< x_min, m (seed 004: intermolecular distance 0.3 nm)
  double max_separation = 4.0e-7;    ///< x_max, m (seed 004: 400 nm)
  /// Reads small_asperity_radius, small_asperity_height, large_asperity_radius,
  /// large_asperity_height (required, m), min_separation, max_separation.
  static RoughVanDerWaalsParams fromYaml(const core::Node& section, double hamaker);
};

/// Seed 004 Eq. (5) for two equal rough spheres of radius R; for an unequal pair R = 2 R*.
class RoughVanDerWaals final : public CohesionForceLaw {
 public:
  explicit RoughVanDerWaals(const RoughVanDerWaalsParams& params) : m_p(params) {}
  double force(double x, const PairGeometry& pair) const override;
  double minSeparation(const PairGeometry&) const override { return m_p.min_separation; }
  double maxSeparation(const PairGeometry&) const override { return m_p.max_separation; }
  std::string_view name() const override { return "rough_van_der_waals"; }
  /// Registry factory.
  static std::unique_ptr<CohesionForceLaw> make(const core::Node& section, double hamaker);

 private:
  RoughVanDerWaalsParams m_p;
};

}  // namespace riser::agglomeration
