#pragma once
/// \file The one list of DSMC collision schemes (one line per scheme) and its factory.

#include <memory>

#include "core/Registry.hpp"
#include "dsmc/CollisionScheme.hpp"

namespace riser::dsmc {

/// Registered schemes: ntc (default), probability.
const core::Registry<CollisionScheme>& collisionSchemes();

/// From `collision:`: model none gives NoCollisions; model dsmc builds `scheme` (default ntc).
std::unique_ptr<CollisionScheme> makeCollisionScheme(const core::Node& collision_section);

}  // namespace riser::dsmc
