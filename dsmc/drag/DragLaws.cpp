#include "dsmc/drag/DragLaws.hpp"

#include "dsmc/drag/Beetstra.hpp"
#include "dsmc/drag/DiFelice.hpp"
#include "dsmc/drag/NoDrag.hpp"
#include "dsmc/drag/Stokes.hpp"
#include "dsmc/drag/WenYu.hpp"

namespace riser::dsmc {

const core::Registry<DragLaw>& dragLaws() {
  static const core::Registry<DragLaw> registry{
      {"di_felice", &DiFelice::make},
      {"beetstra", &Beetstra::make},
      {"wen_yu", &WenYu::make},
      {"stokes", &Stokes::make},
      {"none", &NoDrag::make},
  };
  return registry;
}

std::unique_ptr<DragLaw> makeDragLaw(const core::Node& drag_section) {
  return dragLaws().create(drag_section, "model", "di_felice");
}

}  // namespace riser::dsmc
