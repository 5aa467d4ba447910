#pragma once
/// \file Bonded parcels moving as one body (`agglomeration.tracking.move_as_one_body`).
///
/// A parcel stands for W identical real particles, so a bond between two parcels stands for
/// W bonded pairs, and an agglomerate of n parcels for W replicas of one body of n primaries
/// (one from each member parcel). Each replica moves as one rigid body of mass
/// M_1 = sum_k m_k and the fractal gyration diameter d_eff = d (n/k_f)^{1/D_f}
/// (agglomeration::fractalBody; Sorensen 2001) in the drag law. Over a particle step the body
/// follows the same frozen-coefficient exact solution as a single parcel (ParticleMotion.hpp):
///   V' = V + [k (u_b - V) + a_b] dt phi1(k dt),  dX = V dt + [k (u_b - V) + a_b] dt^2 phi2(k dt),
/// with k = D(d_eff, |u_b - V|, eps_b) / M_1, and u_b, eps_b and a_b (gravity, pressure
/// gradient, cohesive force) mass-weighted over the members. V is the members' mass-weighted
/// mean velocity at the start of the step, so a collision that joins two bodies is a
/// perfectly inelastic merger that conserves momentum.
///
/// Each replica is one compact body, so the members of a body share one position, the
/// centre of mass: the first step after a bond moves the members there (by at most a
/// sub-cell diagonal, since DSMC bonds only parcels of one sub-cell), and from then on they
/// translate together. Sharing a sub-cell and a velocity is what lets DSMC collide the body
/// as one (dsmc/BodyTable.hpp): with its mass, every member taking the same velocity change,
/// and the cross-section of d_eff shared among the member pairs.
///
/// Usage per particle step: begin() after the collisions (bonds made this step count),
/// then the individual ParticleMotion::advance(), then finish(), which replaces each member's
/// individual result by the body's (position = centre + dX, velocity = V') and adds to the
/// exchange the difference between the body's drag impulse, shared among the members by
/// mass, and the members' individual drag impulses, so the gas still receives exactly minus
/// the drag impulse the parcels received (explicit coupling only). Walls then act on members
/// one by one; the next step starts again from the members' mean momentum and centre of mass.

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

#include "agglomeration/AgglomerateTracker.hpp"
#include "particles/ParticleMotion.hpp"
#include "particles/Parcels.hpp"
#include "gas/GasField.hpp"

namespace riser::particles {

class AgglomerateMotion {
 public:
  /// period: domain length in each periodic direction (0: not periodic), for the centre of
  /// mass of a body that straddles a periodic side.
  AgglomerateMotion(const agglomeration::TrackingParams& params, Eigen::Vector2d gravity, Eigen::Vector2d period);

  /// Records the bodies and their members' start state (parcels sorted, after collisions).
  void begin(const Parcels& parcels, const agglomeration::AgglomerateTracker& tracker);
  /// Moves every body as one over dt (see the file comment). `extra_force` as in
  /// ParticleMotion::advance (N per real particle, x and y interleaved, or empty).
  void finish(Parcels& parcels, const gas::GasFieldView& gas, const DragLaw& drag, double dt, DragExchange& exchange,
              std::span<const double> extra_force = {});

  /// Bodies (agglomerates of >= 2 parcels) moved in the last step.
  std::size_t bodies() const { return m_offsets.empty() ? 0 : m_offsets.size() - 1; }

 private:
  struct Member {
    std::size_t index;     ///< parcel index (valid between begin and finish)
    std::size_t cell;      ///< gas cell at the start of the step
    double x, y, u, v, w;  ///< start state
    // Set by finish()'s first pass, reused by its second.
    double mass = 0.0, volume = 0.0;          ///< one real particle
    Eigen::Vector2d grad = Eigen::Vector2d::Zero();  ///< gas pressure gradient at the start position
  };
  Eigen::Vector2d minimumImage(double dx, double dy) const;

  agglomeration::TrackingParams m_params;
  Eigen::Vector2d m_gravity;
  Eigen::Vector2d m_period;
  std::vector<agglomeration::ParcelId> m_ids;
  std::vector<std::size_t> m_offsets;
  std::vector<Member> m_members;
  std::vector<std::uint32_t> m_index_of_id;  ///< parcel index by id (ids are dense counters)
};

}  // namespace riser::particles
