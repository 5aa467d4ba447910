#include "particles/ParticleParams.hpp"

#include "core/Config.hpp"

namespace riser::particles {
namespace {

InletParams readInlet(const core::Node& node) {
  InletParams in;
  const bool mass = node.has("mass_flux"), number = node.has("number_flux");
  if (mass && number) node.fail("number_flux", "give either mass_flux or number_flux, not both");
  if (!mass && !number) return in;
  in.enabled = true;
  in.by_mass = mass;
  if (mass) {
    in.mass_flux = node.quantity("mass_flux", "kg/m^2/s", core::Range::nonNegative(),
                                 "solids mass flux G_s over the inlet (width x depth)");
  } else {
    in.number_flux = node.quantity("number_flux", "1/s", core::Range::nonNegative(),
                                   "real particles entering per second through the whole inlet, width x depth (seed 000 Table 1: 1e6)");
  }
  in.with_gas_velocity = node.flag("with_gas_velocity", false,
                                   "entering parcels take the inlet's gas velocity (boundaries.bottom.gas_velocity; "
                                   "seed 002: the local fluid velocity) instead of `velocity`");
  if (in.with_gas_velocity && node.has("velocity"))
    node.fail("velocity", "give either velocity or with_gas_velocity: true, not both");
  if (!in.with_gas_velocity)
    in.velocity = node.quantity("velocity", "m/s", core::Range::nonNegative(), "vertical velocity of entering parcels; at most one cell per particle step");
  return in;
}

InitialParams readInitial(const core::Node& node) {
  InitialParams init;
  init.solids_fraction = node.number("solids_fraction", 0.0, core::Range::closed(0.0, 0.6),
                                     "solids volume fraction placed uniformly at t = 0");
  init.granular_temperature = node.quantity(
      "granular_temperature", "m^2/s^2", 0.0, core::Range::nonNegative(),
      "variance of each velocity component at t = 0; 3 sigma at most one cell per particle step");
  const auto vel = node.quantities("velocity", "m/s", {0.0, 0.0}, {},
                                   "mean initial velocity [u, v]; at most one cell per particle step");
  if (vel.size() != 2) node.fail("velocity", "expected [u, v]");
  init.velocity_x = vel[0];
  init.velocity_y = vel[1];
  return init;
}

}  // namespace

ParticleParams ParticleParams::fromYaml(const core::Node& node) {
  ParticleParams p;
  p.diameter = node.quantity("diameter", "m", p.diameter, core::Range::positive(), "particle diameter d");
  p.density = node.quantity("density", "kg/m^3", p.density, core::Range::positive(), "particle density rho_s");
  p.restitution = node.number("restitution", p.restitution, core::Range::restitution(),
                              "particle-particle restitution coefficient e");
  p.wall_restitution = node.number("wall_restitution", p.wall_restitution, core::Range::restitution(),
                                   "particle-wall restitution e_w (seed 000 Eq. 17, normal component)");
  p.real_per_parcel = node.number("real_per_parcel", p.real_per_parcel, core::Range::atLeast(1.0),
                                  "real particles per simulated parcel (statistical weight)");
  p.time_step = node.quantity("time_step", "s", p.time_step, core::Range::positive(), "particle time step");
  p.cohesive_force = node.flag("cohesive_force", false,
                               "van der Waals force F_v between parcels of one sub-cell (seed 000 Eq. 6, 11)");
  p.gas_side_conditions =
      node.choice("gas_near_sides", {"first_value", "side_conditions"}, "first_value",
                  "gas velocity seen in the half cell next to a wall, inlet or outlet: the "
                  "first interior value (tracer-conserving at the wall) or the side's "
                  "condition (no-slip profile, keeps the face flux)") == "side_conditions";
  p.inlet = readInlet(node.child("inlet"));
  p.initial = readInitial(node.child("initial"));
  return p;
}

}  // namespace riser::particles
