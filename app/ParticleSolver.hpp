#pragma once
/// \file The particle slot of a run: DSMC parcels (`collision.model: dsmc | none`,
/// DsmcParticles) or resolved soft-sphere DEM particles (`dem`, DemParticles), behind one
/// small interface, so that the run loop, the run output and `riser post` are the same for
/// both paths (as GasPhase does for the gas; CONVENTIONS.md, pattern 2).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "dsmc/ParticleBoundaries.hpp"
#include "dsmc/Parcels.hpp"
#include "gas/GasField.hpp"

namespace riser::agglomeration {
class AgglomerateTracker;
}
namespace riser::dsmc {
class ParticlePhase;
}

namespace riser::app {

struct Case;

/// Per gas cell event counters since the last resetCounters() (shaped like
/// dsmc::CollisionCounters), plus the totals since the start.
struct CollisionCounts {
  std::span<const std::uint64_t> collisions;     ///< collisions (DSMC pair events / new DEM contacts)
  std::span<const std::uint64_t> agglomerating;  ///< of which agglomerating (DEM: none counted)
  std::span<const std::uint64_t> parcel_steps;   ///< sum over particle steps of the parcels in the cell
  std::uint64_t total_collisions = 0;
  std::uint64_t total_agglomerating = 0;
};

class ParticleSolver {
 public:
  virtual ~ParticleSolver() = default;
  /// The particle sub-steps of one gas step of length dt_gas in the frozen gas.
  virtual void advance(const gas::GasFieldView& gas, double dt_gas) = 0;
  /// eps_g per cell from the current positions (seed 000 Eqs. 12-13).
  virtual void porosity(std::span<double> eps_g) const = 0;
  /// Force per unit volume on the gas f = s - beta u_g over the last advance(); the explicit
  /// form (implicit = false) is minus the drag impulse the particles received.
  virtual void interphaseCoupling(std::span<double> beta, std::span<double> s_x, std::span<double> s_y,
                                  bool implicit) const = 0;
  virtual const dsmc::Parcels& parcels() const = 0;
  virtual const dsmc::ParcelBalance& balance() const = 0;
  /// Particle steps taken so far.
  virtual std::uint64_t stepIndex() const = 0;
  /// Sum over real particles of m |v|^2 / 2 (translation), J.
  virtual double kineticEnergy() const = 0;
  virtual CollisionCounts counters() const = 0;
  virtual void resetCounters() = 0;
  /// Agglomerate of each parcel (parcels() order): an id shared by its members, -1 if single.
  virtual std::vector<std::int64_t> agglomerateLabels() const = 0;
  /// The sub-cells of the sub-cell granular temperature diagnostic.
  virtual dsmc::Binning binning() const = 0;
  /// The DSMC phase and its bond tracker for checkpoints; nullptr where checkpoints are
  /// not supported (DEM).
  virtual dsmc::ParticlePhase* dsmcPhase() { return nullptr; }
  virtual const dsmc::ParticlePhase* dsmcPhase() const { return nullptr; }
  virtual agglomeration::AgglomerateTracker* tracker() { return nullptr; }
  virtual const agglomeration::AgglomerateTracker* tracker() const { return nullptr; }
};

/// The particle path `collision.model` selects; takes the case's drag law, collision scheme
/// and DEM set-up (moved out of `c`), and places the initial particles.
std::unique_ptr<ParticleSolver> makeParticleSolver(Case& c);

}  // namespace riser::app
