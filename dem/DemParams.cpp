#include "dem/DemParams.hpp"

#include "core/Config.hpp"

namespace riser::dem {

DemParams DemParams::fromYaml(const core::Node& c) {
  DemParams p;
  p.time_step = c.quantity("time_step", "s", 0.0, core::Range::nonNegative(), "DEM step; 0 = automatic");
  p.rule = c.choice("time_step_rule", {"contact", "rayleigh"}, "contact",
                    "automatic step from the contact duration or the Rayleigh time (seed 002 Eq. 20)") == "rayleigh"
               ? TimeStepRule::Rayleigh
               : TimeStepRule::Contact;
  p.min_steps_per_contact = c.number("min_steps_per_contact", p.min_steps_per_contact, core::Range::atLeast(1.0),
                                     "fewer steps per contact is an error");
  p.steps_per_contact = c.number("steps_per_contact", p.steps_per_contact,
                                 core::Range::atLeast(p.min_steps_per_contact), "automatic step = t_c / this");
  p.rayleigh_fraction = c.number("rayleigh_fraction", p.rayleigh_fraction, core::Range::closed(0.01, 1.0),
                                 "dt = fraction * Rayleigh time");
  p.impact_speed = c.quantity("impact_speed", "m/s", p.impact_speed, core::Range::positive(),
                              "largest expected impact speed (Hertz t_c falls with speed)");
  p.cell_size = c.quantity("cell_size", "m", 0.0, core::Range::nonNegative(),
                           "smallest neighbour cell; 0 = automatic (list range or spacing)");
  p.skin = c.number("neighbour_skin", p.skin, core::Range::closed(0.001, 2.0),
                    "Verlet skin of the neighbour list, in largest particle diameters (speed only)");
  return p;
}

}  // namespace riser::dem
