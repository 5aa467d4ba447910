#include "agglomeration/SquareForce.hpp"

#include "core/Config.hpp"

namespace riser::agglomeration {

SquareForceParams SquareForceParams::fromYaml(const core::Node& s) {
  SquareForceParams p;
  p.max_force = s.quantity("max_force", "N", core::Range::positive(), "F_max of the square-force law (seed 004 Eq. 10)");
  p.max_separation = s.quantity("max_separation", "m", core::Range::positive(),
                                "x_max: range of the square force (seed 004 Eq. 10)");
  return p;
}

std::unique_ptr<CohesionForceLaw> SquareForce::make(const core::Node& section, double /*hamaker*/) {
  return std::make_unique<SquareForce>(SquareForceParams::fromYaml(section));
}

}  // namespace riser::agglomeration
