#include "agglomeration/PairKinematics.hpp"

#include "core/Config.hpp"

namespace riser::agglomeration {

Sticking readSticking(const core::Node& section) {
  const std::string mode = section.choice("sticking", {"full", "normal"}, "full",
                                          "what an agglomerating pair loses: the full relative velocity "
                                          "(seed 000 Eq. 16) or only its normal part");
  return mode == "full" ? Sticking::Full : Sticking::Normal;
}

}  // namespace riser::agglomeration
