#pragma once
/// \file The one list of pressure-correction solvers, selected by name (`gas.solver.pressure_solver`).

#include <memory>
#include <string>
#include <vector>

#include "core/Registry.hpp"
#include "gas/PressureSolver.hpp"

namespace riser::gas {

/// Factories of the pressure solvers (they take their coefficients later, setCoefficients).
using PressureSolverRegistry = core::Registry<std::unique_ptr<PressureSolver>()>;

/// Registered pressure solvers, in registration order (one line per solver, PressureSolvers.cpp).
const PressureSolverRegistry& pressureSolvers();

/// What `gas.solver.pressure_solver` accepts: `auto` and the registered names.
std::vector<std::string> pressureSolverChoices();

/// The solver a run uses for `gas.solver.pressure_solver: configured`, and why (run.log).
struct PressureSolverChoice {
  std::string name;
  std::string reason;
};
/// `auto` picks by what the system looks like: without obstacles its coefficients are uniform
/// while the porosity is, and `fft` solves it directly; obstacles take their solid faces out,
/// the transform solve is then only a PCG preconditioner (tens of iterations per solve), while
/// `eigen` factorises once for as long as ε, β and Δt stay the same and then only
/// back-substitutes (5x less CPU per step for the cylinder wake, docs/gas.md sec. 3).
/// `obstacles`: the grid has bodies.
PressureSolverChoice choosePressureSolver(const std::string& configured, bool obstacles);

}  // namespace riser::gas
