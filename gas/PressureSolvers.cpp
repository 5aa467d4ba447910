#include "gas/PressureSolvers.hpp"

#include <functional>
#include <stdexcept>
#include <utility>

#include "gas/EigenPressureSolver.hpp"
#include "gas/FftPressureSolver.hpp"

namespace riser::gas {
namespace {

using Factory = std::function<std::unique_ptr<PressureSolver>()>;

// The explicit list: one line per solver.
const std::vector<std::pair<std::string, Factory>>& entries() {
  static const std::vector<std::pair<std::string, Factory>> list{
      {"fft", [] { return std::make_unique<FftPressureSolver>(); }},
      {"eigen", [] { return std::make_unique<EigenPressureSolver>(); }},
  };
  return list;
}

}  // namespace

std::vector<std::string> pressureSolverNames() {
  std::vector<std::string> names;
  for (const auto& [name, f] : entries()) names.push_back(name);
  return names;
}

std::unique_ptr<PressureSolver> makePressureSolver(const std::string& name) {
  for (const auto& [n, f] : entries()) {
    if (n == name) return f();
  }
  std::string valid;
  for (const auto& n : pressureSolverNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown pressure solver '" + name + "'; valid: " + valid);
}

}  // namespace riser::gas
