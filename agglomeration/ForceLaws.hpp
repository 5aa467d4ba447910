#pragma once
/// \file The one list of cohesive force laws (one line per law) and its factory.

#include <memory>

#include "agglomeration/CohesionForceLaw.hpp"
#include "core/Registry.hpp"

namespace riser::agglomeration {

/// Registered force laws; the factory argument is the Hamaker constant A, J.
const core::Registry<CohesionForceLaw, double>& forceLaws();

/// Builds the law named by `force_law_section.model` (default van_der_waals).
std::unique_ptr<CohesionForceLaw> makeForceLaw(const core::Node& force_law_section, double hamaker);

}  // namespace riser::agglomeration
