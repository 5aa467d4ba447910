#include "agglomeration/DimensionlessGroups.hpp"

namespace riser::agglomeration {

double riserBondNumber(const CohesionStrength& c, const RiserSystem& s) {
  return bondNumber(c.max_force, s.gas_density * s.terminal_velocity * s.terminal_velocity * s.diameter * s.diameter);  // seed 004 Eq. (15)
}

double riserAgglomerateNumber(const CohesionStrength& c, const RiserSystem& s) {
  return agglomerateNumber(c.critical_velocity, s.terminal_velocity * s.terminal_velocity);  // seed 004 Eq. (16)
}

double shearBondNumber(const CohesionStrength& c, const ShearSystem& s) {
  const double d2 = s.diameter * s.diameter;
  return bondNumber(c.max_force, s.particle_density * s.shear_rate * s.shear_rate * d2 * d2);  // seed 004 Eq. (11)
}

double shearAgglomerateNumber(const CohesionStrength& c, const ShearSystem& s) {
  return agglomerateNumber(c.critical_velocity, s.shear_rate * s.shear_rate * s.diameter * s.diameter);  // Eq. (12)
}

double coolingAgglomerateNumber(const CohesionStrength& c, const CoolingSystem& s) {
  return agglomerateNumber(c.critical_velocity, s.initial_temperature / (s.tau * s.tau));  // seed 004 Eq. (13)
}

double coolingBondNumber(const CohesionStrength& c, const CoolingSystem& s) {
  return bondNumber(c.max_force, s.initial_temperature * s.particle_density * s.diameter * s.diameter /
                                     (s.tau * s.tau));  // seed 004 Eq. (14)
}

double gravityBondNumber(const CohesionStrength& c, const GravitySystem& s) {
  return bondNumber(c.max_force, s.particle_mass * s.gravity);  // seed 004 Eqs. (17), (19), (20)
}

double gravityAgglomerateNumber(const CohesionStrength& c, const GravitySystem& s) {
  // seed 004 Eqs. (18), (21): T_sys = 3 d g is *defined* so that Ag = v_crit^2/(3 d g) as printed;
  // with Eq. (4) literally, 3 T_sys would be 9 d g (see seed errata). We follow Eqs. (18), (21).
  return c.critical_velocity * c.critical_velocity / (3.0 * s.diameter * s.gravity);
}

double stokesNumber(const StokesInputs& in) {
  return in.particle_density * in.velocity * in.diameter * in.diameter /
         (18.0 * in.length * in.gas_viscosity);  // seed 002 Eq. (21)
}

}  // namespace riser::agglomeration
