#pragma once
/// \file `van_der_waals`: smooth sphere-sphere Hamaker force with a cut-off (seed 000 Eq. 11).

#include <memory>

#include "agglomeration/CohesionForceLaw.hpp"

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

/// Parameters of the smooth-sphere van der Waals law.
struct VanDerWaalsParams {
  double hamaker = 1.0e-19;          ///< A, J (seed 000 Table 1)
  double cutoff_distance = 4.0e-10;  ///< s_cut = x_min, m (seed 000: 4e-10 m = 0.4 nm)
  double max_separation = 4.0e-7;    ///< x_max, m (seed 004: 400 nm)
  /// Reads `cutoff_distance`, `max_separation`; A comes from `cohesion.hamaker`.
  static VanDerWaalsParams fromYaml(const core::Node& section, double hamaker);
};

/// F = A R* / (6 s^2), s >= s_cut; for equal spheres R* = d/4 gives seed 000 Eq. (11)
/// F = A d / (24 s^2) (Hamaker 1937, Derjaguin approximation for s << R).
class VanDerWaals final : public CohesionForceLaw {
 public:
  explicit VanDerWaals(const VanDerWaalsParams& params);
  double force(double x, const PairGeometry& pair) const override;
  double minSeparation(const PairGeometry&) const override { return m_p.cutoff_distance; }
  double maxSeparation(const PairGeometry&) const override { return m_p.max_separation; }
  std::string_view name() const override { return "van_der_waals"; }
  const VanDerWaalsParams& params() const { return m_p; }
  /// Registry factory.
  static std::unique_ptr<CohesionForceLaw> make(const core::Node& section, double hamaker);

 private:
  VanDerWaalsParams m_p;
};

}  // namespace riser::agglomeration
