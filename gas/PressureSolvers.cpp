#include "gas/PressureSolvers.hpp"

#include "gas/EigenPressureSolver.hpp"
#include "gas/FftPressureSolver.hpp"

namespace riser::gas {

const PressureSolverRegistry& pressureSolvers() {
  // The explicit list: one line per solver.
  static const PressureSolverRegistry registry{
      {"fft", [] { return std::make_unique<FftPressureSolver>(); }},
      {"eigen", [] { return std::make_unique<EigenPressureSolver>(); }},
  };
  return registry;
}

std::vector<std::string> pressureSolverChoices() {
  std::vector<std::string> names{"auto"};
  for (const std::string& n : pressureSolvers().names()) names.push_back(n);
  return names;
}

PressureSolverChoice choosePressureSolver(const std::string& configured, bool obstacles) {
  if (configured == "auto") {
    if (!obstacles) return {"fft", "auto: no obstacles, uniform coefficients while the porosity is uniform"};
    return {"eigen", "auto: the obstacles make the coefficients non-uniform; LDLT factorised once per set of "
                     "coefficients instead of PCG iterations"};
  }
  if (obstacles && configured == "fft") {
    return {configured, "the obstacles make the coefficients non-uniform: the transform solve preconditions PCG"};
  }
  return {configured, "as configured"};
}

}  // namespace riser::gas
