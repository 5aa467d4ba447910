#pragma once
/// \file The whole particle step, in the order the module owns it:
///   sort by sub-cell -> DSMC collisions -> cohesive force (optional) -> equation of
///   motion (Eq. 6, exact exponential step) -> walls / periodic / outlet -> injection.
/// The app's run driver calls advance() once per gas step; it runs the particle sub-steps
/// (seed 000 Table 1: 1e-7 s particle vs 1e-5 s gas) against the frozen gas and collects
/// the drag exchanged, the porosity and the counters the output needs.

#include <hdf5.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "agglomeration/AgglomerateTracker.hpp"
#include "agglomeration/CohesionForceLaw.hpp"
#include "agglomeration/CollisionRule.hpp"
#include "core/Boundaries.hpp"
#include "core/Grid.hpp"
#include "dsmc/BodyTable.hpp"
#include "dsmc/CohesiveForce.hpp"
#include "dsmc/CollisionOperator.hpp"
#include "gas/GasField.hpp"
#include "particles/AgglomerateMotion.hpp"
#include "particles/LeesEdwards.hpp"
#include "particles/Parcels.hpp"
#include "particles/ObstacleContacts.hpp"
#include "particles/ParticleBoundaries.hpp"
#include "particles/ParticleMotion.hpp"
#include "particles/ParticleParams.hpp"
#include "particles/Porosity.hpp"

namespace riser::core {
class Node;
}

namespace riser::dsmc {

/// What a DsmcStep is built from (named, so tests can build one without YAML).
struct DsmcStepSetup {
  core::Grid grid;
  core::Boundaries sides;
  particles::ParticleParams particles;
  CollisionParams collision;
  std::unique_ptr<particles::DragLaw> drag;
  std::unique_ptr<CollisionScheme> scheme;
  const agglomeration::CollisionRule* rule = nullptr;         ///< must outlive the phase
  const agglomeration::CohesionForceLaw* cohesion = nullptr;  ///< required if particles.cohesive_force
  Eigen::Vector2d gravity{0.0, -9.80665};
  std::uint64_t seed = 1;
  /// Simple shear du_x/dy, 1/s, with Lees-Edwards images across the y faces (0: none, the
  /// plain periodic or walled sides). Needs sides periodic in x and y; set by the periodic box.
  double shear_rate = 0.0;

  /// Reads `particles:` (with `drag:`) and `collision:` from the root of the configuration.
  static DsmcStepSetup fromYaml(const core::Node& root, const core::Grid& grid,
                                     const core::Boundaries& sides, const agglomeration::CollisionRule& rule,
                                     std::uint64_t seed);
};

class DsmcStep {
 public:
  explicit DsmcStep(DsmcStepSetup setup);
  DsmcStep(const DsmcStep&) = delete;  // members point into m_setup
  DsmcStep& operator=(const DsmcStep&) = delete;

  /// Feeds every collision and every parcel leaving the domain to `tracker` (nullptr: off).
  /// Events are applied serially in cell order after each DSMC step, so the bond graph does
  /// not depend on the thread count. `tracker` must outlive the phase. With `params`, bonds
  /// also break when stretched (breakStretchedBonds, once per gas step) and, if params.move_as_one_body,
  /// agglomerates move as one body (AgglomerateMotion.hpp; explicit coupling only) and collide as
  /// one (BodyTable.hpp): a rebound then releases no member of a body.
  void track(agglomeration::AgglomerateTracker* tracker, const agglomeration::TrackingParams& params = {});

  /// Places `particles.initial` (call once before the first step).
  void placeInitial();
  /// One particle step of length dt in the frozen gas.
  void step(const gas::GasFieldView& gas, double dt);
  /// The sub-steps of one gas step: ceil(dt_gas / particles.time_step) equal steps.
  /// Resets and then fills exchange() for this gas step.
  void advance(const gas::GasFieldView& gas, double dt_gas);

  /// eps_g per cell from the current positions (seed 000 Eqs. 12-13, see Porosity.hpp).
  void porosity(std::span<double> eps_g) const;
  /// Interphase coupling for the gas over the last advance(): force per unit volume on the
  /// gas f = s - beta u_g: beta = 0, s = -sum W J / (V dt_gas), so the gas receives exactly
  /// minus the momentum the parcels received.
  void interphaseCoupling(std::span<double> beta, std::span<double> s_x, std::span<double> s_y) const;

  particles::Parcels& parcels() { return m_parcels; }
  const particles::Parcels& parcels() const { return m_parcels; }
  const CollisionOperator& collisions() const { return m_collisions; }
  CollisionOperator& collisions() { return m_collisions; }
  const particles::ParcelBalance& balance() const { return m_boundaries.balance(); }
  const particles::ParticleBoundaries& boundaries() const { return m_boundaries; }
  /// Rebounds of parcels off geometry.obstacles since the start of the run (checkpointed).
  std::uint64_t obstacleContacts() const { return m_obstacles.hits(); }
  const particles::DragExchange& exchange() const { return m_exchange; }
  const particles::ParticleParams& particles() const { return m_setup.particles; }
  const core::Grid& grid() const { return m_setup.grid; }
  /// Particle steps taken so far (the step part of every random key).
  std::uint64_t stepIndex() const { return m_step; }
  /// Continues a checkpointed run: the parcels must already be restored into parcels();
  /// sets the step index (random keys), the parcel balance and the collision counters.
  void restore(std::uint64_t step, const particles::ParcelBalance& balance, const CollisionCounters& counters) {
    m_step = step;
    m_boundaries.restoreBalance(balance);
    m_collisions.restoreCounters(counters);
  }
  /// Checkpoint: parcels, step index, balance and counters into `group` (attributes and
  /// the sub-groups parcels/ and counters/); restore(group) reads them back.
  void save(hid_t group) const;
  void restore(hid_t group);
  /// Wall time of each stage of step(), s, summed over the steps since construction or the
  /// last resetStageTimes(): where a run's particle time goes, and what bench/ measures.
  /// bonds: the tracker's share (collision events, parcels leaving, breaking stretched bonds).
  struct StageTimes {
    double sort = 0.0, collide = 0.0, bonds = 0.0, cohesion = 0.0, push = 0.0, walls = 0.0, inject = 0.0;
    /// (name, seconds) of every stage, in step order (for the run log and summary.json).
    std::array<std::pair<const char*, double>, 7> named() const {
      return {{{"sort", sort},
               {"collide", collide},
               {"bonds", bonds},
               {"cohesion", cohesion},
               {"push", push},
               {"walls", walls},
               {"inject", inject}}};
    }
    double total() const {
      double t = 0.0;
      for (const auto& [name, seconds] : named()) t += seconds;
      return t;
    }
  };
  const StageTimes& stageTimes() const { return m_times; }
  void resetStageTimes() { m_times = {}; }
  /// The Lees-Edwards images of a sheared box (nullptr when shear_rate = 0).
  const particles::LeesEdwards* leesEdwards() const { return m_shear ? &*m_shear : nullptr; }
  /// Parcels that crossed the top and the bottom face of a sheared box since construction.
  const particles::LeesEdwardsCrossings& shearCrossings() const { return m_crossings; }
  /// Sum over real particles of m v (x, y, z), kg m/s.
  Eigen::Vector3d momentum() const;
  /// Sum over real particles of m |v|^2 / 2, J.
  double kineticEnergy() const;

 private:
  DsmcStepSetup m_setup;
  particles::Parcels m_parcels;
  CollisionOperator m_collisions;
  particles::ParticleMotion m_motion;
  particles::ParticleBoundaries m_boundaries;
  particles::ObstacleContacts m_obstacles;  ///< rebound off geometry.obstacles (side-wall model)
  std::unique_ptr<CohesiveForce> m_cohesive;
  particles::DragExchange m_exchange;
  std::vector<double> m_extra_force;
  mutable particles::PorosityScratch m_porosity_cells;  ///< scratch of porosity()
  std::uint64_t m_step = 0;
  agglomeration::AgglomerateTracker* m_tracker = nullptr;
  double m_break_distance = 0.0;                ///< stretched-bond length, m (0: never)
  std::unique_ptr<particles::AgglomerateMotion> m_bodies;  ///< move_as_one_body
  agglomeration::TrackingParams m_tracking;     ///< what track() was given
  BodyTable m_rigid;                            ///< bodies colliding as one this step (move_as_one_body)
  std::uint64_t m_break_checks = 0;             ///< breakStretchedBonds passes so far (paces the tracker's reorder)
  StageTimes m_times;
  std::optional<particles::LeesEdwards> m_shear;  ///< shear_rate != 0
  particles::LeesEdwardsCrossings m_crossings;

  /// Breaks the tracked bonds longer than m_break_distance (minimum image across periodic sides).
  void breakStretchedBonds();
  /// Applies one collision event to the tracker (a rigid body rebounds whole) and says what
  /// it did to the bonds.
  agglomeration::BondChange recordEvent(const CollisionEvent& e);
  /// Applies the last collide()'s events to the tracker, serially in cell order (so the bond
  /// graph does not depend on the thread count), and counts per cell the new bonds and the
  /// re-collisions of bonded pairs among them.
  void recordEvents();
};

}  // namespace riser::dsmc
