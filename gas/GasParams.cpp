#include "gas/GasParams.hpp"

#include <vector>

#include "gas/Deardorff.hpp"
#include "gas/PressureSolvers.hpp"
#include "gas/SubgridModels.hpp"

namespace riser::gas {

SolverParams SolverParams::fromYaml(const core::Node& s) {
  SolverParams p;
  p.max_iterations = static_cast<int>(s.integer("max_iterations", p.max_iterations, core::Range::closed(1, 10000),
                                                "outer SIMPLEC iterations per time step"));
  p.tolerance = s.number("tolerance", p.tolerance, core::Range::positive(),
                         "stop when the normalised mass residual and velocity change fall below this");
  p.pressure_solver = s.choice("pressure_solver", pressureSolverChoices(), p.pressure_solver,
                               "pressure-correction solver: fft (DCT/FFT direct, PCG for variable coefficients), "
                               "eigen (sparse LDLT), or auto (fft without obstacles, eigen with them)");
  p.pressure_tolerance = s.number("pressure_tolerance", p.pressure_tolerance, core::Range::positive(),
                                  "relative residual of iterative pressure solves");
  p.momentum_sweeps = static_cast<int>(s.integer("momentum_sweeps", p.momentum_sweeps, core::Range::closed(1, 1000),
                                                 "symmetric Gauss-Seidel sweeps per momentum solve"));
  const std::string conv = s.choice("convection", {"upwind", "central", "van_leer", "minmod"}, "van_leer",
                                    "convection scheme: upwind, or upwind + deferred correction to central / TVD");
  p.max_nonconverged_fraction =
      s.number("max_nonconverged_fraction", p.max_nonconverged_fraction, core::Range::closed(0.0, 1.0),
               "stop the run when more than this fraction of its gas steps (counted from the 100th) ended at "
               "max_iterations without converging; 1 never stops, and lifts the gas Courant bound (steady marching)");
  p.convection = conv == "upwind" ? Convection::Upwind
                 : conv == "central" ? Convection::Central
                 : conv == "minmod"  ? Convection::Minmod
                                     : Convection::VanLeer;
  return p;
}

InitialParams InitialParams::fromYaml(const core::Node& n) {
  InitialParams p;
  p.from_inlet = n.flag("from_inlet", false, "start from plug flow at the inlet's interstitial velocity");
  p.velocity_x = n.quantity("velocity_x", "m/s", 0.0, {},
                            "uniform initial interstitial x-velocity; Mach <= 0.3, gas CFL <= 0.7");
  p.velocity_y = n.quantity("velocity_y", "m/s", 0.0, {},
                            "uniform initial interstitial y-velocity; Mach <= 0.3, gas CFL <= 0.7");
  return p;
}

GasParams GasParams::fromYaml(const core::Node& gas) {
  GasParams p;
  p.density = gas.quantity("density", "kg/m^3", p.density, core::Range::positive(), "gas density (constant)");
  p.viscosity = gas.quantity("viscosity", "Pa s", p.viscosity, core::Range::positive(), "laminar gas viscosity");
  p.time_step = gas.quantity("time_step", "s", p.time_step, core::Range::positive(), "gas time step");
  p.temperature =
      gas.quantity("temperature", "K", p.temperature, core::Range::positive(),
                   "gas temperature: sets the speed of sound of dry air, sqrt(1.4 R T / M), against "
                   "which velocities are checked (Mach <= 0.3); the model is isothermal");
  p.gravity = gas.quantity("gravity", "m/s^2", p.gravity, {}, "gravitational acceleration, acting in -y");
  const std::vector<double> bf = gas.quantities("body_force", "N/m^3", {0.0, 0.0}, {},
                                                "uniform body force on the gas [x, y] (periodic Poiseuille)");
  if (bf.size() != 2) gas.fail("body_force", "needs two components [x, y]");
  p.body_force_x = bf[0];
  p.body_force_y = bf[1];
  const core::Node sub = gas.child("subgrid");
  p.subgrid_model = subgridModels().select(sub, "model", p.subgrid_model, "subgrid viscosity model");
  p.c_t = DeardorffParams::fromYaml(sub).c_t;  // read for every model so that `c_t` next to `none` is not a typo error
  p.solver = SolverParams::fromYaml(gas.child("solver"));
  p.initial = InitialParams::fromYaml(gas.child("initial"));
  return p;
}

}  // namespace riser::gas
