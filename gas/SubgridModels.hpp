#pragma once
/// \file The one list of subgrid models, selected by name (`gas.subgrid.model`).

#include <memory>
#include <string>
#include <vector>

#include "gas/GasParams.hpp"
#include "gas/SubgridModel.hpp"

namespace riser::gas {

/// Names of the registered subgrid models.
std::vector<std::string> subgridModelNames();
/// Creates the model named in `params.subgrid_model` with its parameters from `params`;
/// throws std::invalid_argument listing the valid names for an unknown one.
std::unique_ptr<SubgridModel> makeSubgridModel(const GasParams& params);

}  // namespace riser::gas
