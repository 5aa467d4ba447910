#pragma once
/// \file The DSMC collision loop, written once (CONVENTIONS.md, pattern 3): for every gas
/// cell and each of its sub-cells, a CollisionScheme picks the colliding pairs, the
/// framework samples the impact geometry, asks the agglomeration::CollisionRule for the
/// outcome, and counts events per gas cell.
///
/// Threads share the cells (OpenMP); every sub-cell draws from its own counter-based
/// streams keyed by (seed, stream, step, bin), so the result is bit-identical for any
/// number of threads.

#include <hdf5.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "agglomeration/CollisionRule.hpp"
#include "core/Grid.hpp"
#include "dsmc/CollisionScheme.hpp"
#include "particles/Parcels.hpp"

namespace riser::core {
class Node;
}

namespace riser::dsmc {

/// The `collision:` section.
struct CollisionParams {
  int subcells_x = 2;              ///< sub-cells across a gas cell
  int subcells_y = 2;              ///< sub-cells along a gas cell
  int subcells_z = 1;              ///< sub-cells through the slab depth (1 in a slab of one layer)
  bool enskog = false;             ///< Carnahan-Starling g0 in the collision rate
  double warn_probability = 0.1;   ///< warn when a scheme's per-parcel load exceeds this
  double warn_candidates = 0.5;    ///< ... or the NTC candidates per parcel exceed this

  /// Reads subcells: [sx, sy] or [sx, sy, sz], enskog, warn_probability, warn_candidates.
  static CollisionParams fromYaml(const core::Node& collision_section);
};

/// Per gas cell event counters, accumulated until reset (docs/output-format.md). A sticking
/// collision either made a new bond (an agglomerating collision) or stuck a pair that was
/// bonded already (issue #18 item 6); only the agglomerate tracker can tell, so new_bonds and
/// bonded_recollisions are filled by DsmcStep when tracking is on and stay zero otherwise.
struct CollisionCounters {
  std::vector<std::uint64_t> collisions;           ///< simulated pair events per cell
  std::vector<std::uint64_t> sticking;             ///< of which the rule said Agglomerate
  std::vector<std::uint64_t> new_bonds;            ///< of which made a new bond (tracking only)
  std::vector<std::uint64_t> bonded_recollisions;  ///< of which stuck a bonded pair again (tracking only)
  std::vector<std::uint64_t> parcel_steps;         ///< sum over steps of the parcels in the cell
  std::uint64_t total_collisions = 0;              ///< since construction (never reset)
  std::uint64_t total_sticking = 0;
  std::uint64_t total_new_bonds = 0;
  std::uint64_t total_bonded_recollisions = 0;
  void resize(std::size_t cells);
  void reset();  ///< zeroes the per-cell arrays (after an output frame)
  /// Checkpoint: the per-cell arrays as datasets and the totals as attributes of `group`.
  void save(hid_t group) const;
  /// What save() wrote; throws if it was written for a grid of another size than `cells`, or
  /// before new bonds and re-collisions were counted apart.
  static CollisionCounters restore(hid_t group, std::size_t cells);
};

/// Candidates whose acceptance ratio exceeded 1 since construction (SubcellCollider::noteOverBound).
struct BoundExcess {
  std::uint64_t candidates = 0;  ///< candidates over the bound (each accepted with probability 1)
  double missed_events = 0.0;    ///< sum of (ratio - 1) over them: expected events not simulated
};

/// Carnahan-Starling radial distribution at contact, g0 = (1 - phi/2) / (1 - phi)^3.
double carnahanStarling(double solids_fraction);

class CollisionOperator {
 public:
  /// `rule` must outlive the operator.
  CollisionOperator(const core::Grid& grid, const CollisionParams& params, std::unique_ptr<CollisionScheme> scheme,
                    const agglomeration::CollisionRule& rule);

  /// The binning the parcels must be sorted with before collide().
  particles::Binning binning() const {
    return {m_grid, m_params.subcells_x, m_params.subcells_y, m_params.subcells_z};
  }
  /// One DSMC step of length dt over all sub-cells. `parcels` must be sorted with
  /// binning(). `step` is the global particle-step index (part of the random key).
  /// `bodies`: the rigid bodies among the parcels, built after that sort (nullptr: none;
  /// tracking.move_as_one_body), whose members collide as one (SubcellCollider).
  void collide(particles::Parcels& parcels, double dt, std::uint64_t seed, std::uint64_t step,
               const BodyTable* bodies = nullptr);

  const CollisionCounters& counters() const { return m_counters; }
  void resetCounters() { m_counters.reset(); }
  /// Continues a checkpointed run with its counters (per-cell arrays must have grid.cells() entries).
  void restoreCounters(const CollisionCounters& counters) { m_counters = counters; }
  /// Adds what the agglomerate tracker made of the sticking events of gas cell `cell` in the
  /// last collide() (DsmcStep applies them): new bonds and re-collisions of bonded pairs.
  void countBondChanges(std::size_t cell, std::uint64_t new_bonds, std::uint64_t bonded_recollisions);
  /// Steps in which the load exceeded its warning threshold.
  std::uint64_t warnedSteps() const { return m_warned_steps; }
  /// What the truncation of over-bound candidates cost so far (a diagnostic; see docs/dsmc.md).
  const BoundExcess& boundExcess() const { return m_bound_excess; }
  const CollisionScheme& scheme() const { return *m_scheme; }
  /// Keeps a log of the events of each step, per gas cell (for agglomerate tracking).
  void logEvents(bool on) { m_log_events = on; }
  /// The events of the last collide(), per gas cell, each cell's in the order they happened.
  const std::vector<std::vector<CollisionEvent>>& events() const { return m_events; }
  const CollisionParams& params() const { return m_params; }
  /// Collects the collisional transfer of x-momentum across y (the sheared box): every event
  /// adds W dp_x,a (y_a - y_b), dp_a the impulse on a, summed per cell and then in cell order.
  void collectShearVirial(bool on);
  /// That sum since collectShearVirial(true), kg m^2/s; over V and the time it is P_xy's
  /// collisional part (docs/dsmc.md, Eq. S7).
  double shearVirial() const { return m_virial_xy; }
  /// SubcellCollider::speedBound() of a step: 4 max_k |v_k| (1 + 1e-9), one pass over the
  /// velocities, >= 2 max_k |v_k - m| for the mean m of any subset of the parcels.
  static double speedBound(const particles::Parcels& parcels);

 private:
  void warnIfOverloaded(double max_load, std::uint64_t step);
  /// The load above which a step warns: NTC candidates or probability per parcel.
  double loadLimit() const;

  const core::Grid* m_grid;
  CollisionParams m_params;
  std::unique_ptr<CollisionScheme> m_scheme;
  const agglomeration::CollisionRule& m_rule;
  CollisionCounters m_counters;
  bool m_log_events = false;
  std::vector<std::vector<CollisionEvent>> m_events;
  std::uint64_t m_warned_steps = 0;
  BoundExcess m_bound_excess;
  bool m_collect_virial = false;
  std::vector<double> m_cell_virial;  ///< the last step's sum per cell (collectShearVirial)
  double m_virial_xy = 0.0;
};

}  // namespace riser::dsmc
