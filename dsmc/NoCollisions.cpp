#include "dsmc/NoCollisions.hpp"

namespace riser::dsmc {

std::unique_ptr<CollisionScheme> NoCollisions::make(const core::Node&) { return std::make_unique<NoCollisions>(); }

}  // namespace riser::dsmc
