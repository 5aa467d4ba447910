#include "agglomeration/NoCohesion.hpp"

namespace riser::agglomeration {

std::unique_ptr<CohesionForceLaw> NoCohesion::make(const core::Node& /*section*/, double /*hamaker*/) {
  return std::make_unique<NoCohesion>();
}

}  // namespace riser::agglomeration
