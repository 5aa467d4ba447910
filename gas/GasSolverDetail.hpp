#pragma once
/// \file Pieces of the gas solver shared by its two source files (GasSolver.cpp: the step,
/// boundaries and diagnostics; GasMomentum.cpp: the momentum equations). Not public API.

#include "core/Boundaries.hpp"

namespace riser::gas::detail {

/// Tangential-velocity condition of a side: Dirichlet (value) or zero gradient.
struct Tangential {
  bool dirichlet = false;
  double value = 0.0;
};

inline Tangential tangential(const core::Boundary& b) {
  switch (b.kind) {
    case core::BoundaryKind::Wall: return {!b.slip, b.slip ? 0.0 : b.wall_velocity};
    case core::BoundaryKind::Inlet: return {true, 0.0};    // plug inflow: no tangential velocity
    case core::BoundaryKind::Outlet: return {false, 0.0};  // zero gradient
    case core::BoundaryKind::Periodic: return {false, 0.0};
  }
  return {};
}


}  // namespace riser::gas::detail
