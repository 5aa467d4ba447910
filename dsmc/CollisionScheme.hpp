#pragma once
/// \file A DSMC collision scheme decides which parcel pairs of one sub-cell collide in a
/// step; the framework (CollisionOperator) owns the loop over sub-cells, the impact
/// geometry, the outcome rule and the counting (CONVENTIONS.md, pattern 3).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>
#include <string_view>

#include "agglomeration/CollisionRule.hpp"
#include "core/Random.hpp"

namespace riser::particles {
class Parcels;
}

namespace riser::dsmc {

class BodyTable;

/// The framework's view of one sub-cell during one step, handed to a scheme. Indices a, b
/// are local to the sub-cell, 0 <= a < size(). Not thread-shared: one per sub-cell visit.
/// One resolved collision, for agglomerate tracking: the two parcel ids and the outcome.
struct CollisionEvent {
  std::uint64_t a = 0, b = 0;
  bool agglomerated = false;
};

class SubcellCollider {
 public:
  /// Parcels in this sub-cell.
  std::size_t size() const { return m_count; }
  /// |v_a - v_b| (3 components), m/s.
  double relativeSpeed(std::size_t a, std::size_t b) const;
  /// An upper bound of |v_a - v_b| over all pairs: 2 max_k |v_k - mean| (triangle
  /// inequality), exact, O(n) and stateless, so no g_max has to be carried between steps.
  double maxRelativeSpeed() const;
  /// A cheap upper bound of maxRelativeSpeed() shared by every sub-cell of the step,
  /// 4 max_k |v_k| over all parcels (|v_a - m| <= |v_a| + |m| <= 2 max |v|), with a margin
  /// for round-off: a scheme may use it to skip a sub-cell that cannot have a candidate.
  double speedBound() const { return m_speed_bound; }
  /// The load above which the framework warns (noteLoad); a sub-cell skipped on bounds
  /// must have had its bound at or below it, so that the warning is unchanged.
  double loadLimit() const { return m_load_limit; }
  /// Collision cross-section pi ((d_a + d_b)/2)^2 of the pair, m^2. A member of a rigid body
  /// (BodyTable) counts with the body's collision diameter, and the pair's share of it:
  /// sigma_AB / (n_A n_B) for the n_A n_B member pairs of entities A, B (n = 1 for a single
  /// parcel), 0 within one body (docs/dsmc.md, "Rigid bodies").
  double crossSection(std::size_t a, std::size_t b) const;
  /// An upper bound of crossSection() over the sub-cell's pairs, pi s_max^2 with s = d for a
  /// single parcel and d_body / sqrt(n) for a member (exact for single parcels), m^2.
  double maxCrossSection() const;
  /// P_ab / (sigma_ab g_ab): probability per unit (cross-section x relative speed) that a given
  /// parcel of the pair meets one real particle of the other in the step,
  /// W g0 dt / V_sub (m^-3 s), with W real particles per parcel and g0 the Enskog factor.
  double kernel(std::size_t a, std::size_t b) const;
  /// Largest kernel() in the sub-cell.
  double maxKernel() const { return m_max_weight * m_kernel_per_weight; }
  /// Random numbers for choosing candidates (Stream::CollisionPairs, keyed by step and bin).
  core::RandomStream& pairStream() { return m_pairs; }
  /// Random numbers for accepting candidates (Stream::CollisionAcceptance).
  core::RandomStream& acceptanceStream() { return m_acceptance; }
  /// A uniformly chosen local index different from a (needs size() >= 2).
  std::size_t otherThan(std::size_t a) {
    const std::size_t k = m_pairs.below(m_count - 1);
    return k >= a ? k + 1 : k;
  }
  /// Resolves a collision of a with b: impact parameter sampled uniformly on the
  /// cross-section, outcome from the CollisionRule, velocities written back, counted. A member
  /// of a rigid body collides with the body's mass, and every member takes its velocity change.
  void collide(std::size_t a, std::size_t b);
  /// Reports the per-parcel collision probability (or candidate load) the scheme used, for
  /// the time-step warning.
  void noteLoad(double load) { m_max_load = load > m_max_load ? load : m_max_load; }
  /// Reports a candidate whose acceptance ratio exceeded 1 (its bound, computed from the
  /// velocities at the start of the sub-cell's step, was overtaken by a collision earlier in
  /// the step): it was accepted with probability 1 instead of `ratio`, so ratio - 1 expected
  /// events were lost (CollisionOperator::boundExcess()).
  void noteOverBound(double ratio) {
    ++m_over_bound;
    m_missed_events += ratio - 1.0;
  }

 private:
  friend class CollisionOperator;
  /// What every sub-cell of one step shares.
  struct StepBounds {
    double speed = 0.0;       ///< speedBound()
    double load_limit = 0.0;  ///< loadLimit()
  };
  SubcellCollider(particles::Parcels& parcels, std::size_t begin, std::size_t count, double kernel_per_weight,
                  const agglomeration::CollisionRule& rule, std::uint64_t seed, std::uint64_t step,
                  std::uint64_t bin, std::vector<CollisionEvent>* events, const StepBounds& bounds,
                  const BodyTable* bodies);
  /// crossSection() when the sub-cell holds a member of a rigid body.
  double bodyCrossSection(std::size_t a, std::size_t b) const;
  /// Largest s of maxCrossSection() over the sub-cell's parcels, m.
  double majorantDiameter() const;
  /// Mass the rule sees for parcel k: its body's M_1, or one real particle's.
  double entityMass(std::size_t k) const;
  /// Writes the rule's velocity for k: to k alone, or the change to every member of its body.
  void setVelocity(std::size_t k, const Eigen::Vector3d& before, const Eigen::Vector3d& after);
  double* m_u;
  double* m_v;
  double* m_w;
  const double* m_y;  ///< positions across the shear, for the collisional stress
  const double* m_d;
  const double* m_rho;
  const double* m_weight;
  const std::uint64_t* m_id;
  /// Body of each parcel (BodyTable::bodyOf), or nullptr when no parcel here is in a body.
  const std::uint32_t* m_body = nullptr;
  const BodyTable* m_bodies = nullptr;
  std::size_t m_begin;                    ///< first parcel (members are listed by sorted index)
  std::vector<CollisionEvent>* m_events;  ///< the gas cell's event log, or nullptr when off
  std::size_t m_count;
  double m_kernel_per_weight;
  double m_max_weight = 0.0, m_max_diameter = 0.0;
  double m_speed_bound, m_load_limit;
  const agglomeration::CollisionRule& m_rule;
  core::RandomStream m_pairs, m_acceptance, m_geometry;
  std::uint64_t m_collisions = 0, m_sticking = 0, m_over_bound = 0;
  double m_max_load = 0.0, m_missed_events = 0.0;
  bool m_collect_virial = false;  ///< CollisionOperator::collectShearVirial
  double m_virial_xy = 0.0;       ///< sum of W dp_x (y_a - y_b) over this sub-cell's events, kg m^2/s
};

/// What the load a scheme reports through noteLoad() measures; it picks the time-step warning
/// threshold (CollisionParams::warn_probability or warn_candidates).
enum class LoadMeasure { Probability, Candidates };

/// How candidate pairs are chosen and accepted in one sub-cell.
class CollisionScheme {
 public:
  virtual ~CollisionScheme() = default;
  /// Chooses and accepts pairs in one sub-cell, calling sub.collide(a, b) for each event.
  virtual void collideSubcell(SubcellCollider& sub) const = 0;
  /// Registered name (as in YAML).
  virtual std::string_view name() const = 0;
  /// Name of the load noteLoad() reports, for the warning text.
  virtual std::string_view loadName() const = 0;
  /// What that load measures (which warning threshold applies).
  virtual LoadMeasure loadMeasure() const = 0;
};

}  // namespace riser::dsmc
