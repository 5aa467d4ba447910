#include "agglomeration/CohesionParams.hpp"

#include "agglomeration/ForceLaws.hpp"
#include "agglomeration/Hamaker.hpp"
#include "core/Config.hpp"

namespace riser::agglomeration {

namespace {
constexpr const char* HAMAKER_DOC = "Hamaker constant A (a value, or {value, lifshitz: {...}})";

/// Reads `hamaker` into p.hamaker / p.hamaker_lifshitz.
void readHamaker(const core::Node& s, CohesionParams& p) {
  if (!s.isMap("hamaker")) {
    p.hamaker = s.quantity("hamaker", "J", p.hamaker, core::Range::positive(), HAMAKER_DOC);
    return;
  }
  const core::Node h = s.child("hamaker");
  if (h.has("lifshitz")) p.hamaker_lifshitz = lifshitzHamaker(LifshitzParams::fromYaml(h.child("lifshitz")));
  if (h.has("value")) {
    p.hamaker = h.quantity("value", "J", core::Range::positive(), "explicit Hamaker constant (wins over lifshitz)");
  } else if (p.hamaker_lifshitz) {
    p.hamaker = *p.hamaker_lifshitz;
  } else {
    s.fail("hamaker", "a hamaker map needs `value` or `lifshitz`");
  }
}
}  // namespace

CohesionParams CohesionParams::fromYaml(const core::Node& s) {
  CohesionParams p;
  readHamaker(s, p);
  p.contact_distance = s.quantity("contact_distance", "m", p.contact_distance, core::Range::positive(),
                                  "z0: particle inter-contact distance (seed 000 Eq. 14)");
  p.limiting_contact_pressure =
      s.quantity("limiting_contact_pressure", "Pa", p.limiting_contact_pressure, core::Range::positive(),
                 "P_p: material limiting contact pressure (seed 000 Eq. 14)");
  p.force_law = makeForceLaw(s.child("force_law"), p.hamaker);
  return p;
}

}  // namespace riser::agglomeration
