#pragma once
/// \file Parameters of the gas phase, read from the `gas:` section (SI inside).

#include <string>

#include "core/Config.hpp"

namespace riser::gas {

/// Deferred-correction target of the convection scheme (implicit part is always upwind).
enum class Convection { Upwind, Central, VanLeer, Minmod };

/// SIMPLEC iteration controls (`gas.solver`).
struct SolverParams {
  int max_iterations = 20;           ///< outer SIMPLEC iterations per step
  double tolerance = 1e-6;           ///< on the normalised mass residual and velocity change
  std::string pressure_solver = "auto";  ///< auto | fft | eigen (choosePressureSolver)
  double pressure_tolerance = 1e-12;    ///< relative residual of the iterative pressure solves
  int momentum_sweeps = 1;          ///< symmetric Gauss–Seidel sweeps per momentum solve
  Convection convection = Convection::VanLeer;
  /// Stop the run when more than this fraction of its gas steps (from the 100th on) ended
  /// at max_iterations without converging (ConvergenceMonitor); 1 never stops.
  double max_nonconverged_fraction = 0.5;
  static SolverParams fromYaml(const core::Node& solver);
};

/// Initial gas velocity (`gas.initial`); by default zero, as in seed 000 sec. 2.4.
struct InitialParams {
  double velocity_x = 0.0;  ///< m/s, interstitial, uniform
  double velocity_y = 0.0;  ///< m/s
  bool from_inlet = false;  ///< start from the inlet's interstitial velocity (plug flow) instead
  static InitialParams fromYaml(const core::Node& initial);
};

/// Everything the gas solver needs besides the grid and the boundaries.
struct GasParams {
  double density = 1.2;         ///< kg/m^3
  double viscosity = 1.5e-5;    ///< laminar, Pa s
  double time_step = 1e-5;      ///< s
  double temperature = 293.15;  ///< K, for the speed of sound of the Mach-number check only
  double gravity = 9.80665;     ///< m/s^2, acting in -y
  double body_force_x = 0.0;    ///< N/m^3, acts like an imposed -dp/dx (weighted by ε_g)
  double body_force_y = 0.0;    ///< N/m^3
  std::string subgrid_model = "deardorff";
  double c_t = 0.1;             ///< Deardorff constant (seed 000 Eq. 5); 0 switches it off
  SolverParams solver;
  InitialParams initial;
  /// Reads `gas:`; the subgrid node is read by the subgrid registry (see SubgridModels.hpp).
  static GasParams fromYaml(const core::Node& gas);
};

}  // namespace riser::gas
