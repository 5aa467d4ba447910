#pragma once
/// \file The soft-sphere DEM particle step (`collision: {model: dem}`), the resolved
/// alternative to the DSMC collision path: every particle is real (weight 1), moves as a 3D
/// sphere (velocity and angular velocity with three components) and interacts through a
/// ContactLaw plus an optional cohesive force law. In a slab of one layer (depth <= d, seed
/// 000's monolayer) every centre stays on the mid-plane z = depth/2 and contacts have in-plane
/// normals; in a deeper slab the centres move in z, contacts have the full 3D normal, and the
/// front and back faces (boundaries.front_back) are soft walls (sides 4, 5) or periodic.
///
/// One step (velocity Verlet, half-kick / drift / force / half-kick):
///   v += F dt / 2m, omega += T dt / 2I -> x += v dt -> periodic wrap (across the y faces
///   the Lees-Edwards images of simple shear, if setup.shear_rate), open sides remove ->
///   neighbour list (rebuilt when stale) -> pair and wall contacts (new contact = one
///   collision) -> second half-kick.
/// Forces at the end of a step are kept for the first half-kick of the next, so a step
/// costs one force evaluation. The contact list is sorted by (id_lo, id_hi) and carries the
/// tangential spring from step to step; nothing allocates once the buffers have grown.
///
/// OpenMP: threads share the listed pairs (NeighbourList); each pair is evaluated once
/// and written as a contact record (force, torque) into its thread's list, never into the
/// particles. The lists are merged and sorted by (id_lo, id_hi), and the forces are added
/// to the particles in that order, so every sum has a fixed order and the result is
/// bit-identical for any number of threads (tested).

#include <Eigen/Core>
#include <hdf5.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "agglomeration/CohesionForceLaw.hpp"
#include "core/Boundaries.hpp"
#include "core/Grid.hpp"
#include "particles/LeesEdwards.hpp"
#include "particles/ParticleBoundaries.hpp"
#include "particles/Parcels.hpp"
#include "dem/ContactLaw.hpp"
#include "dem/DemParams.hpp"
#include "dem/NeighbourList.hpp"
#include "dem/ObstacleContact.hpp"

namespace riser::core {
class Node;
}

namespace riser::dem {

struct Kick;

/// What a DemStep is built from (named, so tests build one without YAML).
struct DemStepSetup {
  core::Grid grid;               ///< domain and the cells the counters are binned on
  core::Boundaries sides;        ///< wall | periodic; inlet/outlet sides are open (particles leave)
  DemParams dem;
  std::unique_ptr<ContactLaw> contact;
  const agglomeration::CohesionForceLaw* cohesion = nullptr;  ///< nullptr: no cohesion; must outlive the phase
  bool wall_cohesion = false;    ///< cohesion also between particles and walls
  double reference_diameter = 1.0e-6;  ///< smallest particle: sets the time step, m
  double reference_density = 1600.0;   ///< kg/m^3
  Eigen::Vector2d gravity{0.0, 0.0};   ///< m/s^2
  /// du_x/dy of simple shear by Lees-Edwards images across the y faces (needs periodic x and
  /// y; 0: plain periodic images), 1/s.
  double shear_rate = 0.0;

  /// Reads `collision:` (DemParams, `contact:`, `wall_cohesion`) and particles.diameter /
  /// density from the root; `cohesion` is the force law the caller built (may be nullptr).
  static DemStepSetup fromYaml(const core::Node& root, const core::Grid& grid, const core::Boundaries& sides,
                                const agglomeration::CohesionForceLaw* cohesion);
};

/// Initial state of one DEM particle.
struct DemParticle {
  particles::ParcelState state;             ///< position, velocity, diameter, density (weight ignored: 1)
  double omega_x = 0.0, omega_y = 0.0, omega_z = 0.0;  ///< angular velocity, rad/s
};

/// Contact counters, shaped like dsmc::CollisionCounters: per gas cell, until reset. A new
/// contact within the cohesive range either makes a bond or re-collides a bonded pair, whose
/// particles stayed within reach since they last touched (issue #18 item 6; Contact::collided).
struct DemCounters {
  std::vector<std::uint64_t> collisions;           ///< new particle-particle contacts (cell of the lower id)
  std::vector<std::uint64_t> new_bonds;            ///< of which made a bond
  std::vector<std::uint64_t> bonded_recollisions;  ///< of which touched a bonded pair again
  std::vector<std::uint64_t> contact_steps;        ///< sum over steps of particle contacts in progress
  std::vector<std::uint64_t> parcel_steps;         ///< sum over steps of the particles in the cell
  std::uint64_t total_collisions = 0;              ///< since construction (never reset)
  std::uint64_t total_new_bonds = 0;
  std::uint64_t total_bonded_recollisions = 0;
  std::uint64_t total_wall_collisions = 0;
  std::uint64_t total_obstacle_collisions = 0;  ///< new contacts with geometry.obstacles
  std::uint64_t total_contact_steps = 0;
  void resize(std::size_t cells);
  void reset();  ///< zeroes the per-cell arrays
};

/// Connected components of cohesive contacts (pairs closer than the force law's x_max).
struct Agglomerates {
  std::vector<std::uint32_t> label;  ///< component of each particle (0 .. count-1)
  std::vector<std::uint32_t> size;   ///< particles per component
  /// Components with at least two particles.
  std::size_t multiplets() const;
};

/// One persistent contact (or cohesive bond) between particle ids a < b (b >= OBSTACLE_KEY: a
/// body of geometry.obstacles, b >= WALL_KEY: a side wall).
struct Contact {
  std::uint64_t a = 0, b = 0;
  double xi[3] = {0.0, 0.0, 0.0};  ///< tangential spring displacement of a relative to b, m
  std::uint32_t i = 0, j = 0;      ///< indices at the last force evaluation
  bool touching = false;           ///< mechanical contact (else only within cohesive range)
  bool bonded = false;             ///< within the cohesive range (agglomerate bond)
  bool fresh = false;              ///< touching now but not at the previous step (a collision)
  /// Has touched since the pair came within reach: a bond, while bonded (a new contact of
  /// such a pair is a re-collision, not a new bond).
  bool collided = false;
  /// The pair was a bond at the previous step (what a fresh contact is counted as; set every
  /// step from the previous contact, so not saved).
  bool was_bond = false;
  double force[3] = {0.0, 0.0, 0.0};   ///< on a (contact + cohesion; b gets minus this), N
  double torque[3] = {0.0, 0.0, 0.0};  ///< n x F_t: torque on a and on b per unit radius, N
};

class DemStep {
 public:
  explicit DemStep(DemStepSetup setup);
  DemStep(const DemStep&) = delete;
  DemStep& operator=(const DemStep&) = delete;

  /// Adds a particle present at the start (balance().initial) and returns its index.
  std::size_t add(const DemParticle& particle);
  /// Adds a particle that entered through the inlet (balance().injected, mass_in).
  std::size_t inject(const DemParticle& particle);
  /// The step advance() uses: configured, or automatic from the time-step rule, s.
  double timeStep() const { return m_dt; }
  /// Largest allowed step: t_c / min_steps_per_contact of the reference pair, s.
  double maxTimeStep() const { return m_dt_max; }
  /// Contact duration of two reference particles (particle-particle), s.
  double contactDuration() const { return m_t_contact; }
  /// One velocity-Verlet step; throws std::invalid_argument if dt > maxTimeStep().
  void step(double dt);
  /// Sub-steps of an outer (gas) step: ceil(dt_outer / timeStep()) equal steps.
  void advance(double dt_outer);

  particles::Parcels& parcels() { return m_parcels; }
  const particles::Parcels& parcels() const { return m_parcels; }
  std::span<double> omegaX() { return m_ox; }
  std::span<double> omegaY() { return m_oy; }
  std::span<double> omegaZ() { return m_oz; }
  std::span<const double> omegaX() const { return m_ox; }
  std::span<const double> omegaY() const { return m_oy; }
  std::span<const double> omegaZ() const { return m_oz; }
  /// Per-particle external force (drag from the caller), N; kept until overwritten and held
  /// constant over each step, so a step of length dt delivers exactly F_ext dt.
  std::span<double> externalForceX() { return m_ext_x; }
  std::span<double> externalForceY() { return m_ext_y; }
  /// The contact list after the last step, sorted by (a, b).
  std::span<const Contact> contacts() const { return m_contacts; }
  /// Particle-particle contacts touching now.
  std::size_t touchingContacts() const;
  const DemCounters& counters() const { return m_counters; }
  void resetCounters() { m_counters.reset(); }
  const particles::ParcelBalance& balance() const { return m_balance; }
  /// Connected components of bonded contacts.
  Agglomerates agglomerates() const;
  double time() const { return m_time; }
  std::uint64_t stepIndex() const { return m_step; }
  /// Sum of m v, kg m/s.
  Eigen::Vector3d momentum() const;
  /// Sum of m |v|^2/2 + I |omega|^2/2, J.
  double kineticEnergy() const;
  /// Sum over the particle-particle contacts of (r_a - r_b) (x) F_a, the contact part of the
  /// virial: the collisional pressure tensor is this over the box volume (Allen & Tildesley
  /// Eq. 2.60), J. At the positions of the last force evaluation (after step()).
  Eigen::Matrix3d contactVirial() const;
  /// The Lees-Edwards images (setup.shear_rate != 0), else nullptr.
  const particles::LeesEdwards* leesEdwards() const { return m_shear ? &*m_shear : nullptr; }
  /// Crossings of the sheared y faces since the start.
  const particles::LeesEdwardsCrossings& shearCrossings() const { return m_crossings; }
  const ContactLaw& contactLaw() const { return *m_setup.contact; }
  /// Checkpoint: particles with their angular velocities, the forces held for the next
  /// half-kick, the contact list with its tangential springs, counters, balance, clock.
  void save(hid_t group) const;
  /// Restores what save() wrote into this freshly built step of the same case.
  void restore(hid_t group);

  /// True when every centre stays on the mid-plane (a slab of one layer, depth <= d).
  bool planar() const { return m_planar; }
  /// The neighbour list (diagnostics: builds, cells).
  const NeighbourList& neighbours() const { return m_list; }

  /// Key of the wall on `side` (0 left, 1 right, 2 bottom, 3 top, 4 front z = 0, 5 back
  /// z = depth) in Contact::b.
  static constexpr std::uint64_t WALL_KEY = ~std::uint64_t{0} - 5;
  /// Key of obstacle k in Contact::b: OBSTACLE_KEY + k, below the walls' keys.
  static constexpr std::uint64_t OBSTACLE_KEY = WALL_KEY - ObstacleContact::MAX_OBSTACLES;
  /// Whether Contact::b is a wall or a body rather than a particle.
  static constexpr bool isBoundaryKey(std::uint64_t b) { return b >= OBSTACLE_KEY; }

 private:
  void chooseTimeStep();
  Kick kicker(double half_dt);
  void kick(double half_dt);
  /// Forces to m g, torques to 0 (all particles, or only those that had contacts).
  void resetForces();
  /// First half-kick, drift and periodic wrap in one pass.
  void kickDrift(double half_dt, double dt);
  /// Removes the particles that left through an open (inlet/outlet) side.
  void removeLeaving();
  /// Cohesive / adhesive reach beyond touching (m_range_extra), then the list if stale.
  void updateNeighbours();
  void computeForces(double dt, bool count);
  void pairContact(std::uint32_t i, std::uint32_t j, double dt, std::vector<Contact>& out) const;
  void wallContacts(std::uint32_t i, double dt, std::vector<Contact>& out) const;
  /// `key_b`: WALL_KEY + side or OBSTACLE_KEY + body; `n` from the centre into the wall.
  void wallContact(std::uint32_t i, std::uint64_t key_b, double overlap, const Eigen::Vector3d& n, double dt,
                   std::vector<Contact>& out) const;
  /// Whether a pair at `overlap` touches: it overlaps, or it touched at the last step and has
  /// not yet stretched beyond the law's break overlap (an adhesive neck outlives zero overlap).
  bool touches(const Contact* prev, double overlap, const PairProperties& pair) const;
  /// The mechanical part of the touching contact c: carries the spring over from `prev`, sets
  /// f to the contact force on a and c's torque per unit radius, marks c fresh if new.
  /// `contact_velocity`: of a's contact point relative to b's.
  void touchingForce(Contact& c, const Contact* prev, const PairProperties& pair, const Eigen::Vector3d& n,
                     double overlap, const Eigen::Vector3d& contact_velocity, double dt,
                     Eigen::Vector3d& f) const;
  /// Adds the forces and torques of m_next (sorted) to the particles and counts collisions.
  void applyContacts(bool count);
  /// Spring-dashpot-friction of one touching contact; returns the force on a and writes the
  /// torque arm's force (tangential part).
  void contactForce(const PairProperties& pair, const Eigen::Vector3d& n, double overlap,
                    const Eigen::Vector3d& g, double* xi, double dt, Eigen::Vector3d& f_on_a,
                    Eigen::Vector3d& f_tangential) const;
  const Contact* previous(std::uint64_t a, std::uint64_t b) const;

  /// The per-particle fields beside Parcels, by checkpoint name (Self: DemStep or const DemStep).
  template <class Self>
  static auto sideFields(Self& s);

  DemStepSetup m_setup;
  particles::Parcels m_parcels;
  std::vector<double> m_ox, m_oy, m_oz, m_fx, m_fy, m_fz, m_tx, m_ty, m_tz, m_ext_x, m_ext_y;
  std::vector<Contact> m_contacts, m_next;
  std::vector<std::vector<Contact>> m_thread_contacts;  ///< per OpenMP thread, merged into m_next
  NeighbourList m_list;
  NeighbourBox m_box;   ///< the domain as the list sees it (z periodic only off the monolayer)
  std::optional<particles::LeesEdwards> m_shear;  ///< setup.shear_rate != 0 (m_box.shear points here)
  particles::LeesEdwardsCrossings m_crossings;
  bool m_planar = true; ///< one layer: z stays on the mid-plane
  bool m_has_walls = false;  ///< some side is a wall, or there are obstacles (else the wall pass is skipped)
  double m_moved = 0.0;      ///< bound on every particle's displacement since the list build, m
  // Sparse forces: m_touched lists the particles with contact forces or torques (m_loaded[k]
  // = 1); every other particle's force is exactly m g and its torque 0. Valid when m_sparse.
  std::vector<std::uint32_t> m_touched;
  std::vector<std::uint8_t> m_loaded;
  bool m_sparse = false;
  std::vector<std::uint8_t> m_remove;
  double m_range_extra = 0.0;  ///< cohesive reach beyond touching, m
  double m_dt = 0.0, m_dt_max = 0.0, m_t_contact = 0.0;
  double m_max_diameter = 0.0;
  double m_time = 0.0;
  std::uint64_t m_step = 0;
  bool m_forces_valid = false;
  DemCounters m_counters;
  particles::ParcelBalance m_balance;
  ObstacleContact m_obstacles;  ///< geometry.obstacles as walls (dem/ObstacleContact.hpp)
};

}  // namespace riser::dem
