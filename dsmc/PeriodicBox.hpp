#pragma once
/// \file A homogeneous periodic box of parcels in a quiescent gas, without walls or gravity:
/// the kinetic-theory verification cases (collision frequency, Haff's law, Maxwellian).
///
/// YAML (`box:` plus the usual `particles:` and `collision:` sections):
///   box: {parcels: 100000, solids_fraction: 0.01, granular_temperature: 1e-4 m^2/s^2,
///         cells: [8, 8], distribution: maxwellian | uniform, collision_time_fraction: 0.02,
///         shape: slab | cube, depth: 1 um, front_back: periodic | wall, shear_rate: 0 1/s}
/// A slab (default) is square with depth = one particle diameter (seed 000's monolayer) or
/// `depth`, its faces periodic or walls; a cube is periodic in all three directions, its
/// depth its side. The side follows from the parcel count and the solids fraction. With
/// collision_time_fraction > 0 the particle step is that fraction of the current mean
/// collision time 1/nu(theta) (adaptive, for cooling). shear_rate != 0 shears the box in x
/// with Lees-Edwards images across the y faces (particles/LeesEdwards.hpp): the mean flow is
/// u_x = gamma (y - L_y/2), and every temperature below is then that of the peculiar
/// velocities u - u_x(y) (docs/dsmc.md, "Simple shear").

#include <memory>
#include <string>
#include <vector>

#include "agglomeration/CollisionRule.hpp"
#include "dsmc/DsmcStep.hpp"
#include "gas/GasField.hpp"

namespace riser::core {
class Node;
}

namespace riser::dsmc {

struct BoxParams {
  long parcels = 100000;
  double solids_fraction = 0.01;
  double granular_temperature = 1.0e-4;  ///< m^2/s^2 per component
  int cells_x = 8, cells_y = 8;
  bool uniform = false;                  ///< initial velocities uniform instead of Maxwellian
  double collision_time_fraction = 0.0;  ///< > 0: adaptive dt = fraction / nu(theta)
  bool cube = false;                     ///< a 3D periodic cube instead of a slab
  double depth = 0.0;                    ///< slab depth, m (0: one particle diameter)
  bool face_walls = false;               ///< slab faces are walls (particles.wall_restitution)
  double shear_rate = 0.0;               ///< du_x/dy, 1/s (0: no shear, Lees-Edwards off)
  /// Reads `box:`; `diameter` is the particle's (the default slab depth).
  static BoxParams fromYaml(const core::Node& box, double diameter);
};

/// Kinetic theory of hard spheres (seed 000 Eq. 19, read as collisions per particle per
/// second counted once per pair): f_c = (12/sqrt(pi)) (eps_s/d) g0 sqrt(theta); every
/// collision involves two particles, so a particle collides nu = 2 f_c times per second.
double collisionsPerParticle(double solids_fraction, double diameter, double g0, double theta);

/// Second Sonine coefficient a2 = <c^4>/<c^4>_Maxwell - 1 of the homogeneous cooling state of
/// smooth inelastic hard spheres in `dimensions` dimensions, first Sonine approximation
/// (van Noije & Ernst 1998, Granular Matter 1:57):
///   a2 = 16 (1 - e)(1 - 2 e^2) / (9 + 24 d + (8 d - 41) e + 30 e^2 (1 - e)).
/// The DSMC here collides 3D velocities (u, v, w) with 3D contact normals, so d = 3 applies.
double sonineA2(double restitution, int dimensions);

/// Cooling rate of the homogeneous cooling state over its Maxwellian value, 1 + 3 a2/16
/// (van Noije & Ernst 1998; the same factor for every d: Garzo & Dufty 1999, PRE 59:5895,
/// zeta* ~ 1 + 3c/32 with their c = 2 a2).
double sonineCoolingFactor(double a2);

class PeriodicBox {
 public:
  /// Reads box:, particles:, collision:, run.seed from the root; `rule` must outlive the box.
  PeriodicBox(const core::Node& root, const agglomeration::CollisionRule& rule);

  /// One particle step; dt from particles.time_step or the adaptive rule.
  void step();
  /// Steps until the simulated time reaches t_end (the last step is shortened to land on it).
  void runUntil(double t_end);

  double time() const { return m_time; }
  /// theta = <|v - <v>|^2> / 3 over all parcels, m^2/s^2.
  double granularTemperature() const;
  /// theta from the peculiar velocities relative to each DSMC collision cell's own mean,
  /// pooled unbiased: sum_b sum_k |v_k - <v>_b|^2 / (3 sum_b (n_b - 1)). This is the
  /// thermal temperature of the homogeneous gas; it excludes the (collision-invariant)
  /// drift of each collision cell, which parcels that stay in one sub-cell for thousands of
  /// collision times cannot exchange (see docs/dsmc.md, Haff's law).
  double collisionCellTemperature() const;
  /// a2 = (3/5) <c^4>/<c^2>^2 - 1 of the same peculiar velocities c (relative to each
  /// collision cell's mean), the 3D fourth cumulant that sonineA2() predicts (0 for a
  /// Maxwellian, whose <c^4>/<c^2>^2 = 15/9).
  double collisionCellSonineA2() const;
  /// Exact solids fraction N W V_p / V_box.
  double solidsFraction() const;
  /// Number density of centres next to a face wall: N W / (L^2 (depth - d)), the centres'
  /// range being [d/2, depth - d/2] (ParticleBoundaries), 1/m^3.
  double faceNumberDensity() const;
  /// Variance of w, m^2/s^2 (the mean is zero in the box).
  double depthTemperature() const;
  /// nu of collisionsPerParticle() at the collision-cell theta, with g0 = 1 or Carnahan-Starling.
  double theoryCollisionsPerParticle() const;
  /// Draws fresh velocities (the configured distribution, zero mean; a sheared box adds the
  /// mean flow u_x(y)) for replica k of an ensemble; positions are kept (they are uncorrelated
  /// with velocities).
  void drawVelocities(std::uint64_t replica);
  /// The kinetic pressure tensor of the peculiar velocities c = v - u_x(y) e_x, P_ij =
  /// (1/V) sum W m c_i c_j, Pa, and theta = <|c|^2>/3 (the sheared box's granular temperature).
  struct KineticStress {
    double theta = 0.0, p_xx = 0.0, p_yy = 0.0, p_zz = 0.0, p_xy = 0.0;
  };
  KineticStress kineticStress() const;
  /// x-velocity of the mean flow at height y: gamma (y - L_y/2), 0 without shear, m/s.
  double meanVelocity(double y) const;
  /// Box volume, m^3.
  double volume() const;
  /// Time step the next step() would take.
  double nextTimeStep() const;
  DsmcStep& phase() { return *m_phase; }
  const DsmcStep& phase() const { return *m_phase; }
  const BoxParams& params() const { return m_box; }

 private:
  void place(std::uint64_t seed);
  BoxParams m_box;
  std::unique_ptr<gas::QuiescentGas> m_gas;
  std::unique_ptr<DsmcStep> m_phase;
  double m_time = 0.0;
  double m_fixed_dt = 0.0;
  std::uint64_t m_seed = 1;
  /// collisionCellTemperature's per-bin sums, kept so that the per-step call allocates nothing.
  struct BinMoments {
    double n, su, sv, sw, s2;
  };
  mutable std::vector<BinMoments> m_moments;
  mutable particles::BinLocator m_locate;
};

}  // namespace riser::dsmc
