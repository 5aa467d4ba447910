#pragma once
// Steady wake of a circular cylinder in a vertical channel (flow in +y: uniform inlet at the
// bottom, outlet p = 0 at the top, free-slip sides), run to a steady state by implicit time
// marching, with the drag coefficient and the recirculation length for the comparison with
// Dennis & Chang (1970, J. Fluid Mech. 42, 471): Re = 20: C_D = 2.045, L/D = 0.94;
// Re = 40: C_D = 1.522, L/D = 2.345 (their Table 1; L from the rear surface).
// Units: D = U = ρ = 1, μ = 1/Re, depth 1.

#include <chrono>
#include <cmath>
#include <string>

#include "GasTestUtil.hpp"

namespace riser::gas::test {

struct WakeCase {
  double re = 40.0;
  int cells_per_diameter = 20;  ///< D/Δx
  double width = 30.0;          ///< channel width / D
  double upstream = 10.0;       ///< inlet to cylinder centre / D
  double downstream = 20.0;     ///< cylinder centre to outlet / D
  double cfl = 2.0;             ///< U Δt / Δx
  double steady = 1e-5;         ///< stop when max |Δu| per step < steady · U Δt U/D (|∂u/∂t| D/U² below it)
  int max_steps = 20000;
  std::string pressure_solver = "auto";
  /// Half the channel: the axis is the left side, free-slip, which is the symmetry plane of the
  /// steady wake (zero normal velocity, mirrored tangential velocity and pressure); `width`
  /// is then the full channel's.
  bool half = true;
};

struct WakeResult {
  double drag = 0.0;           ///< C_D = F_y / (½ ρ U² D depth)
  double lift = 0.0;           ///< C_L = F_x / (½ ρ U² D depth)
  double recirculation = 0.0;  ///< L/D, from the rear surface to where v on the axis turns positive
  int steps = 0;
  double seconds = 0.0;
  double mass_residual = 0.0;  ///< of the last step
};

/// The channel, or its half x ≥ 0 with the axis at x = 0. The full channel has nx odd, so
/// that the axis x = W/2 is a column of v faces.
inline core::Grid wakeGrid(const WakeCase& c) {
  const double dx = 1.0 / c.cells_per_diameter;
  int nx = static_cast<int>(std::lround((c.half ? 0.5 : 1.0) * c.width / dx));
  if (!c.half && nx % 2 == 0) ++nx;
  const int ny = static_cast<int>(std::lround((c.upstream + c.downstream) / dx));
  core::Grid grid = core::Grid::uniform(nx, ny, nx * dx, ny * dx, 1.0);
  grid.obstacles.push_back(core::Obstacle::circle(c.half ? 0.0 : 0.5 * grid.width, c.upstream, 1.0));
  return grid;
}

inline core::Boundaries wakeBoundaries() {
  core::Boundaries bc;
  bc.left = wall();
  bc.left.slip = true;
  bc.right = bc.left;
  bc.bottom = inlet(1.0);
  bc.top = outlet(0.0);
  return bc;
}

inline GasParams wakeParams(const WakeCase& c) {
  GasParams p = laminar(1.0, 1.0 / c.re, c.cfl / c.cells_per_diameter);
  p.initial.from_inlet = true;
  p.solver.pressure_solver = c.pressure_solver;
  p.solver.momentum_sweeps = 2;
  p.solver.max_iterations = 3;
  return p;
}

/// L/D on the axis: the first v face behind the cylinder where v ≥ 0, interpolated linearly.
/// On the half channel the column next to the axis, Δx/2 from it (∂v/∂x = 0 on the axis, so
/// it differs from the axis by O(Δx²)).
inline double recirculationLength(const GasSolver& gas, double y_centre, bool half) {
  const core::Grid& g = gas.grid();
  const int i = half ? 0 : g.nx / 2;  // the axis column (nx odd)
  const double rear = y_centre + 0.5;
  double y_prev = rear, v_prev = 0.0;  // no-slip at the rear stagnation point
  for (int j = 0; j <= g.ny; ++j) {
    const double y = j * g.dy;
    if (y <= rear) continue;
    const double v = gas.v()[static_cast<std::size_t>(i) + static_cast<std::size_t>(g.nx) * j];
    if (v >= 0.0 && y_prev > rear) return y_prev + (y - y_prev) * (-v_prev) / (v - v_prev) - rear;
    if (v >= 0.0) return 0.0;  // no reverse flow
    y_prev = y;
    v_prev = v;
  }
  return g.height - rear;
}

inline WakeResult wakeResult(const GasSolver& gas, const WakeCase& c) {
  WakeResult r;
  const Eigen::Vector2d f = gas.obstacleForces()[0];
  const double q = 0.5 * 1.0 * 1.0 * 1.0 * gas.grid().depth * (c.half ? 0.5 : 1.0);  // ½ ρ U² D depth (of the half)
  r.drag = f.y() / q;
  r.lift = c.half ? 0.0 : f.x() / q;  // the half body's x-force is the symmetry plane's
  r.recirculation = recirculationLength(gas, c.upstream, c.half);
  return r;
}

inline WakeResult runWake(const WakeCase& c) {
  GasSolver gas(wakeGrid(c), wakeBoundaries(), wakeParams(c));
  const auto t0 = std::chrono::steady_clock::now();
  const double dt = gas.params().time_step;
  const int steps = runToSteady(gas, 1.0, c.steady * dt, c.max_steps);
  WakeResult r = wakeResult(gas, c);
  r.steps = steps;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace riser::gas::test
