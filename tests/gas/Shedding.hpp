#pragma once
// Periodic vortex shedding at Re = 100: the benchmark 2D-2 of Schäfer & Turek (1996,
// "Benchmark computations of laminar flow around a cylinder", Notes Numer. Fluid Mech. 52,
// 547), in its own units and geometry, the flow of inputs/cylinder_wake_re100.yaml: a channel
// H = 0.41 wide and L = 2.2 long, no-slip walls, a cylinder D = 0.1 centred 0.2 from the
// inlet and 0.2 from one wall (0.21 from the other: the asymmetry that starts the shedding),
// parabolic inflow of mean U = 1 (peak 1.5), ρ = 1, ν = 1e-3: Re = U D / ν = 100.
// Vertical here (flow in +y): the benchmark's x is our y, its y our x, so its lift is our F_x.
// Coefficients C = F / (½ ρ U² D depth); St = f D / U (their Table 4: St 0.295–0.305,
// C_D,max 3.22–3.24, C_L,max 0.99–1.01).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "GasTestUtil.hpp"

namespace riser::gas::test {

struct SheddingCase {
  int cells_per_diameter = 10;  ///< D/Δx; the width 4.1 D needs a multiple of 10
  double time_step = 2e-3;      ///< s (CFL 0.3 at the peak inflow for D/Δx = 10)
  double end_time = 8.0;        ///< s (80 D/U)
  double window = 3.0;          ///< analysis over the last `window` seconds
};

struct SheddingResult {
  std::vector<double> time, drag, lift;  ///< every step
  double strouhal = 0.0;                 ///< f D / U from the lift's up-crossings in the window; 0 if < 3
  int periods = 0;                       ///< whole periods in the window
  double period_spread = 0.0;            ///< (max − min) / mean of the periods in the window
  double drag_mean = 0.0, drag_max = 0.0, lift_max = 0.0, lift_min = 0.0;  ///< over those periods
  int nonconverged = 0;            ///< steps that ended at max_iterations
  double last_nonconverged = 0.0;  ///< time of the last of them, s (0: none)
  double seconds = 0.0;
};

constexpr double ST_WIDTH = 0.41, ST_LENGTH = 2.2, ST_D = 0.1, ST_CENTRE = 0.2, ST_NU = 1e-3, ST_U = 1.0;

inline GasSolver schaferTurekSolver(const SheddingCase& c) {
  const double dx = ST_D / c.cells_per_diameter;
  const int nx = static_cast<int>(std::lround(ST_WIDTH / dx)),
            ny = static_cast<int>(std::lround(ST_LENGTH / dx));
  core::Grid grid = core::Grid::uniform(nx, ny, ST_WIDTH, ST_LENGTH, 1.0);
  grid.obstacles.push_back(core::Obstacle::circle(ST_CENTRE, ST_CENTRE, ST_D));
  core::Boundaries bc;
  bc.left = wall();
  bc.right = wall();
  bc.bottom = inlet(ST_U);
  bc.bottom.profile = core::InletProfile::Parabolic;
  bc.top = outlet(0.0);
  GasParams p = laminar(1.0, ST_NU, c.time_step);
  p.initial.from_inlet = true;  // the parabola in every row
  return GasSolver(grid, bc, p);
}

/// Times where s − mean(s) crosses zero upwards, interpolated linearly between samples.
inline std::vector<double> upCrossings(const std::vector<double>& t, const std::vector<double>& s,
                                       double mean) {
  std::vector<double> out;
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const double a = s[k] - mean, b = s[k + 1] - mean;
    if (a < 0.0 && b >= 0.0) out.push_back(t[k] - a * (t[k + 1] - t[k]) / (b - a));
  }
  return out;
}

/// St, the period spread and the force extremes over the whole periods of the window.
inline void analyseShedding(SheddingResult& r, double window) {
  const double t0 = r.time.back() - window;
  std::vector<double> t, l;
  for (std::size_t k = 0; k < r.time.size(); ++k)
    if (r.time[k] >= t0) {
      t.push_back(r.time[k]);
      l.push_back(r.lift[k]);
    }
  double mean = 0.0;
  for (double x : l) mean += x / static_cast<double>(l.size());
  const std::vector<double> tc = upCrossings(t, l, mean);
  if (tc.size() < 3) return;
  r.periods = static_cast<int>(tc.size()) - 1;
  r.strouhal = r.periods / (tc.back() - tc.front()) * ST_D / ST_U;
  double pmin = 1e300, pmax = 0.0;
  for (std::size_t k = 1; k < tc.size(); ++k) {
    pmin = std::min(pmin, tc[k] - tc[k - 1]);
    pmax = std::max(pmax, tc[k] - tc[k - 1]);
  }
  r.period_spread = (pmax - pmin) * r.periods / (tc.back() - tc.front());
  r.drag_max = r.lift_max = -1e300;
  r.lift_min = 1e300;
  int n = 0;
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    if (r.time[k] < tc.front() || r.time[k] > tc.back()) continue;
    r.drag_mean += r.drag[k];
    ++n;
    r.drag_max = std::max(r.drag_max, r.drag[k]);
    r.lift_max = std::max(r.lift_max, r.lift[k]);
    r.lift_min = std::min(r.lift_min, r.lift[k]);
  }
  r.drag_mean /= n;
}

inline SheddingResult runShedding(const SheddingCase& c) {
  GasSolver gas = schaferTurekSolver(c);
  SheddingResult r;
  const auto start = std::chrono::steady_clock::now();
  const double q = 0.5 * 1.0 * ST_U * ST_U * ST_D * gas.grid().depth;  // ½ ρ U² D depth
  const int steps = static_cast<int>(std::lround(c.end_time / c.time_step));
  for (int n = 1; n <= steps; ++n) {
    if (!gas.advance().converged) {
      ++r.nonconverged;
      r.last_nonconverged = n * c.time_step;
    }
    const Eigen::Vector2d f = gas.obstacleForces()[0];
    r.time.push_back(n * c.time_step);
    r.drag.push_back(f.y() / q);
    r.lift.push_back(f.x() / q);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  analyseShedding(r, c.window);
  return r;
}

}  // namespace riser::gas::test
