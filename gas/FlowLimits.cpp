#include "gas/FlowLimits.hpp"

#include <cmath>

#include "core/Constants.hpp"

namespace riser::gas {

double speedOfSound(double temperature) {
  return std::sqrt(core::AIR_HEAT_CAPACITY_RATIO * core::MOLAR_GAS_CONSTANT * temperature /
                   core::AIR_MOLAR_MASS);
}

}  // namespace riser::gas
