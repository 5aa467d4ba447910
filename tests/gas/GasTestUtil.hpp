#pragma once
// Helpers shared by the gas tests: building a solver without YAML, running to steady state.

#include <cmath>
#include <vector>

#include "core/Boundaries.hpp"
#include "core/Grid.hpp"
#include "gas/GasSolver.hpp"

namespace riser::gas::test {

inline core::Boundary wall(double velocity = 0.0) {
  core::Boundary b;
  b.kind = core::BoundaryKind::Wall;
  b.wall_velocity = velocity;
  return b;
}
inline core::Boundary periodic() {
  core::Boundary b;
  b.kind = core::BoundaryKind::Periodic;
  return b;
}
inline core::Boundary inlet(double u) {
  core::Boundary b;
  b.kind = core::BoundaryKind::Inlet;
  b.gas_velocity = u;
  return b;
}
inline core::Boundary outlet(double p = 0.0) {
  core::Boundary b;
  b.kind = core::BoundaryKind::Outlet;
  b.pressure = p;
  return b;
}

/// Laminar, gravity-free parameters with the given density, viscosity and time step.
inline GasParams laminar(double density, double viscosity, double dt) {
  GasParams p;
  p.density = density;
  p.viscosity = viscosity;
  p.time_step = dt;
  p.gravity = 0.0;
  p.subgrid_model = "none";
  p.c_t = 0.0;
  return p;
}

/// Max |Δφ| between two states, over both components.
inline double maxChange(const std::vector<double>& a, std::span<const double> b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

/// Steps until the velocity changes by less than `tol * scale` per step (or max_steps).
inline int runToSteady(GasSolver& gas, double scale, double tol, int max_steps) {
  std::vector<double> u(gas.u().begin(), gas.u().end()), v(gas.v().begin(), gas.v().end());
  for (int n = 1; n <= max_steps; ++n) {
    gas.advance();
    const double du = std::max(maxChange(u, gas.u()), maxChange(v, gas.v()));
    if (du < tol * scale) return n;
    u.assign(gas.u().begin(), gas.u().end());
    v.assign(gas.v().begin(), gas.v().end());
  }
  return max_steps;
}

}  // namespace riser::gas::test
