#pragma once
/// \file The `collision:` section when `collision.model: dem`.

#include <cstdint>

namespace riser::core {
class Node;
}

namespace riser::dem {

/// How the DEM step is chosen.
enum class TimeStepRule { Contact, Rayleigh };

/// DEM integration parameters (the contact law has its own `contact:` node).
struct DemParams {
  double time_step = 0.0;          ///< s; 0 = automatic from the rule below
  TimeStepRule rule = TimeStepRule::Contact;
  double steps_per_contact = 50.0; ///< automatic step = t_c / steps_per_contact
  double min_steps_per_contact = 20.0;  ///< a configured step with fewer is an error
  double rayleigh_fraction = 0.2;  ///< rule rayleigh: dt = fraction * dt_R (seed 002 Eq. 20)
  double impact_speed = 1.0;       ///< speed used for speed-dependent t_c (Hertz), m/s
  double cell_size = 0.0;          ///< smallest neighbour cell, m; 0 = automatic (NeighbourList)
  double skin = 0.3;               ///< Verlet skin of the neighbour list, in largest diameters
  /// Reads time_step (s), time_step_rule (contact | rayleigh), steps_per_contact,
  /// min_steps_per_contact, rayleigh_fraction, impact_speed (m/s), cell_size (m),
  /// neighbour_skin (fraction of the largest diameter).
  static DemParams fromYaml(const core::Node& collision);
};

}  // namespace riser::dem
