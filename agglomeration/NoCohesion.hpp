#pragma once
/// \file The `none` cohesive force law: F_c = 0 everywhere.

#include <memory>

#include "agglomeration/CohesionForceLaw.hpp"

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

/// No cohesion: W = 0, so the energy rule's v_crit = 0 and nothing agglomerates.
class NoCohesion final : public CohesionForceLaw {
 public:
  double force(double, const PairGeometry&) const override { return 0.0; }
  double minSeparation(const PairGeometry&) const override { return 0.0; }
  double maxSeparation(const PairGeometry&) const override { return 0.0; }
  std::string_view name() const override { return "none"; }
  /// Registry factory (reads nothing).
  static std::unique_ptr<CohesionForceLaw> make(const core::Node& section, double hamaker);
};

}  // namespace riser::agglomeration
