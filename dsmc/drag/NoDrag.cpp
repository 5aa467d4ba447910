#include "dsmc/drag/NoDrag.hpp"

namespace riser::dsmc {

std::unique_ptr<DragLaw> NoDrag::make(const core::Node&) { return std::make_unique<NoDrag>(); }

}  // namespace riser::dsmc
