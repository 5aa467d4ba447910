#pragma once
/// \file `square_force`: constant force F_max up to x_max, zero beyond (seed 004 Eq. 10,
/// Liu et al., AIChE J. 64 (2018) 2329).

#include <memory>

#include "agglomeration/CohesionForceLaw.hpp"

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

/// Parameters of the square-force law.
struct SquareForceParams {
  double max_force = 0.0;       ///< F_max, N
  double max_separation = 0.0;  ///< x_max, m
  /// Reads `max_force` (N) and `max_separation` (m), both required.
  static SquareForceParams fromYaml(const core::Node& section);
};

/// F_sf(x) = F_max for x <= x_max, 0 beyond (seed 004 Eq. 10); W = F_max x_max exactly.
class SquareForce final : public CohesionForceLaw {
 public:
  explicit SquareForce(const SquareForceParams& params) : m_p(params) {}
  double force(double x, const PairGeometry&) const override { return x <= m_p.max_separation ? m_p.max_force : 0.0; }
  double minSeparation(const PairGeometry&) const override { return 0.0; }
  double maxSeparation(const PairGeometry&) const override { return m_p.max_separation; }
  std::string_view name() const override { return "square_force"; }
  /// Registry factory (the Hamaker constant is not used).
  static std::unique_ptr<CohesionForceLaw> make(const core::Node& section, double hamaker);

 private:
  SquareForceParams m_p;
};

}  // namespace riser::agglomeration
