#pragma once
/// \file The one list of pressure-correction solvers, selected by name (`gas.solver.pressure_solver`).

#include <memory>
#include <string>
#include <vector>

#include "gas/PressureSolver.hpp"

namespace riser::gas {

/// Names of the registered pressure solvers, in registration order.
std::vector<std::string> pressureSolverNames();
/// Creates the named solver; throws std::invalid_argument listing the valid names.
std::unique_ptr<PressureSolver> makePressureSolver(const std::string& name);

}  // namespace riser::gas
