#pragma once
/// \file The `particles:` section: material, parcel weight, time step, inlet and initial state.

#include "agglomeration/ParticleMaterial.hpp"
#include "core/Constants.hpp"

namespace riser::core {
class Node;
}

namespace riser::particles {

/// `particles.inlet`: either a mass flux or a number flux; both are reported after conversion.
struct InletParams {
  bool enabled = false;      ///< an inlet flux was given
  bool by_mass = true;       ///< the input gave mass_flux (else number_flux)
  double mass_flux = 0.0;    ///< G_s, kg/m^2/s over the inlet cross-section width x depth
  double number_flux = 0.0;  ///< real particles entering per second (seed 000 Table 1: 1e6)
  double velocity = 0.0;     ///< vertical velocity of entering parcels, m/s
  /// Enter with the gas velocity of the inlet (seed 002: "the local fluid velocity"); the
  /// inlet's gas is uniform, so that is boundaries.bottom.gas_velocity (superficial, which is
  /// the interstitial velocity at the dilute inlet to eps_s, below 1e-5 in seed 002).
  bool with_gas_velocity = false;

  /// Vertical velocity of entering parcels at an inlet of superficial gas velocity `inlet_gas_velocity`, m/s.
  double entryVelocity(double inlet_gas_velocity) const { return with_gas_velocity ? inlet_gas_velocity : velocity; }

  /// Real particles per second through an inlet of `area` (m^2) for particles of `mass` (kg).
  double realRate(double area, double mass) const { return by_mass ? mass_flux * area / mass : number_flux; }
  /// Mass flux, kg/m^2/s, whichever way it was given.
  double massFlux(double area, double mass) const { return by_mass ? mass_flux : number_flux * mass / area; }
};

/// `particles.initial`: parcels placed uniformly at t = 0 with Maxwellian fluctuations.
struct InitialParams {
  double solids_fraction = 0.0;       ///< eps_s (pseudo-3D volume fraction)
  double granular_temperature = 0.0;  ///< theta, m^2/s^2 (variance of each component)
  double velocity_x = 0.0, velocity_y = 0.0;  ///< mean velocity, m/s
};

struct ParticleParams {
  double diameter = 1.0e-6;        ///< d, m (seed 000 Table 1)
  double density = 1600.0;         ///< rho_s, kg/m^3 (Table 1)
  double restitution = 0.6;        ///< e, particle-particle (Table 1)
  double wall_restitution = 0.6;   ///< e_w, particle-wall (Table 1, Eq. 17)
  double real_per_parcel = 100.0;  ///< W, real particles per parcel (Table 1)
  double time_step = 1.0e-7;       ///< particle time step, s (Table 1)
  bool cohesive_force = false;     ///< F_v of seed 000 Eq. (6) between sub-cell neighbours
  /// The gas velocity parcels see next to a non-periodic side: false, the first interior
  /// value up to the side; true, the side's condition (gas::SideProfile). docs/dsmc.md.
  bool gas_side_conditions = false;
  InletParams inlet;
  InitialParams initial;

  double mass() const { return density * volume(); }
  double volume() const { return core::sphereVolume(diameter); }
  /// The material the collision rules see.
  agglomeration::ParticleMaterial material() const { return {density, diameter, restitution}; }
  /// Stokes relaxation time tau_p = m / (3 pi mu d) = rho_s d^2 / (18 mu) in gas of viscosity mu, s.
  double stokesRelaxationTime(double gas_viscosity) const {
    return density * diameter * diameter / (18.0 * gas_viscosity);
  }
  /// Parcels the initial state places in a domain of `domain_volume` (m^3): eps_s V / (V_p W),
  /// before rounding.
  double initialParcels(double domain_volume) const {
    return initial.solids_fraction * domain_volume / (volume() * real_per_parcel);
  }

  /// Reads `particles:` (the `drag:` child is read by makeDragLaw).
  static ParticleParams fromYaml(const core::Node& particles);
};

}  // namespace riser::particles
