#include "gas/SubgridModels.hpp"

#include <functional>
#include <stdexcept>
#include <utility>

#include "gas/Deardorff.hpp"
#include "gas/NoSubgrid.hpp"

namespace riser::gas {
namespace {

using Factory = std::function<std::unique_ptr<SubgridModel>(const GasParams&)>;

// The explicit list: one line per model.
const std::vector<std::pair<std::string, Factory>>& entries() {
  static const std::vector<std::pair<std::string, Factory>> list{
      {"deardorff", [](const GasParams& p) { return std::make_unique<Deardorff>(DeardorffParams{p.c_t}); }},
      {"none", [](const GasParams&) { return std::make_unique<NoSubgrid>(); }},
  };
  return list;
}

}  // namespace

std::vector<std::string> subgridModelNames() {
  std::vector<std::string> names;
  for (const auto& [name, f] : entries()) names.push_back(name);
  return names;
}

std::unique_ptr<SubgridModel> makeSubgridModel(const GasParams& params) {
  for (const auto& [n, f] : entries()) {
    if (n == params.subgrid_model) return f(params);
  }
  std::string valid;
  for (const auto& n : subgridModelNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown subgrid model '" + params.subgrid_model + "'; valid: " + valid);
}

}  // namespace riser::gas
