#pragma once
/// \file The particle slot of a run: DSMC parcels (dsmc::DsmcPhase, `collision.model: dsmc |
/// none`) or resolved soft-sphere DEM particles (dem::DemPhase, `dem`), behind one small
/// interface, so that the run loop, the run output, checkpoints and `riser post` are the
/// same for both paths (as gas::GasPhase is for the gas; CONVENTIONS.md, patterns 2 and 16).

#include <hdf5.h>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "gas/GasField.hpp"
#include "particles/ParticleBoundaries.hpp"
#include "particles/Parcels.hpp"

namespace riser::particles {

/// Per gas cell event counters since the last resetCounters(), plus the totals since the start.
/// A sticking collision is either a new bond (an agglomerating collision) or a re-collision
/// of a pair bonded already, which sticks again without changing the agglomerates (issue #18
/// item 6): sticking = new_bonds + bonded_recollisions wherever bonds_counted.
struct CollisionCounts {
  std::span<const std::uint64_t> collisions;  ///< collisions (DSMC pair events / new DEM contacts)
  /// of which stuck: DSMC, the outcome rule said Agglomerate; DEM, a new contact within the
  /// cohesive range
  std::span<const std::uint64_t> sticking;
  std::span<const std::uint64_t> new_bonds;            ///< of which made a bond (zero unless bonds_counted)
  std::span<const std::uint64_t> bonded_recollisions;  ///< of which stuck a bonded pair again (idem)
  std::span<const std::uint64_t> parcel_steps;         ///< sum over particle steps of the parcels in the cell
  std::uint64_t total_collisions = 0;
  std::uint64_t total_sticking = 0;
  std::uint64_t total_new_bonds = 0;
  std::uint64_t total_bonded_recollisions = 0;
  /// Whether the path knows the bonds, so that new bonds and re-collisions are counted apart
  /// (DSMC: agglomeration.tracking.enabled; DEM: always, from its contact list).
  bool bonds_counted = false;
  /// Contacts of particles with geometry.obstacles since the start (DSMC: rebounds; DEM: new
  /// touching contacts), never reset.
  std::uint64_t total_obstacle_contacts = 0;
};

class ParticlePhase {
 public:
  virtual ~ParticlePhase() = default;
  /// The particle sub-steps of one gas step of length dt_gas in the frozen gas.
  virtual void advance(const gas::GasFieldView& gas, double dt_gas) = 0;
  /// eps_g per cell from the current positions (seed 000 Eqs. 12-13).
  virtual void porosity(std::span<double> eps_g) const = 0;
  /// Force per unit volume on the gas f = s - beta u_g over the last advance(): beta = 0 and
  /// s minus the drag impulse the particles received (DragExchange::gasCoupling).
  virtual void interphaseCoupling(std::span<double> beta, std::span<double> s_x,
                                  std::span<double> s_y) const = 0;
  virtual const Parcels& parcels() const = 0;
  virtual const ParcelBalance& balance() const = 0;
  /// Particle steps taken so far.
  virtual std::uint64_t stepIndex() const = 0;
  /// Sum over real particles of m |v|^2 / 2 (translation), J.
  virtual double kineticEnergy() const = 0;
  virtual CollisionCounts counters() const = 0;
  virtual void resetCounters() = 0;
  /// Agglomerate of each parcel (parcels() order): an id shared by its members, -1 if single.
  virtual std::vector<std::int64_t> agglomerateLabels() const = 0;
  /// The sub-cells of the sub-cell granular temperature diagnostic.
  virtual Binning binning() const = 0;
  /// Wall time of each stage of the particle step in this invocation, (name, s), in step
  /// order, for run.log and summary.json; empty where the path keeps no stage times.
  virtual std::vector<std::pair<std::string, double>> stageTimes() const = 0;

  /// Writes everything the path needs to continue bit-identically into the checkpoint
  /// group `group` (the module owns its layout; CONVENTIONS.md, pattern 17).
  virtual void save(hid_t group) const = 0;
  /// Restores what save() wrote into this freshly built phase of the same case.
  virtual void restore(hid_t group) = 0;
};

}  // namespace riser::particles
