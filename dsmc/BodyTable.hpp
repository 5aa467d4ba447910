#pragma once
/// \file Which parcels collide as one rigid body in a DSMC step (`tracking.move_as_one_body`).
///
/// An agglomerate of n bonded parcels is W replicas of one body of n primaries
/// (particles/AgglomerateMotion.hpp). In a collision the body takes part as a whole: mass
/// M_1 = sum of the members' primary masses, collision diameter
/// d_body = d (n/k_f)^{1/D_f} (agglomeration::fractalBody, Sorensen 2001 Eq. 1), and every member
/// takes the same velocity change (SubcellCollider, docs/dsmc.md "Rigid bodies").
///
/// Built after the sort and before the collisions, from the bonds made up to the previous
/// step: AgglomerateMotion moved each body's members to one point, so they share a sub-cell
/// and a velocity, and a sub-cell's collider finds every member of its bodies among its own
/// parcels. A body whose members are not all in one sub-cell (bonds restored from a run
/// without move_as_one_body, or made by hand) is left out for that step: its members collide
/// as single parcels, as without move_as_one_body, until the motion step has gathered them.

#include <cstdint>
#include <span>
#include <vector>

#include "agglomeration/AgglomerateTracker.hpp"
#include "particles/Parcels.hpp"

namespace riser::dsmc {

class BodyTable {
 public:
  /// bodyOf() of a parcel in no body.
  static constexpr std::uint32_t NONE = ~std::uint32_t{0};

  /// One rigid body of the step.
  struct Body {
    double mass = 0.0;            ///< M_1, one replica: sum of the members' primary masses, kg
    double diameter = 0.0;        ///< collision diameter d_body, m
    double count = 0.0;           ///< n, members (primaries of one replica)
    double bound_diameter = 0.0;  ///< d_body / sqrt(n), the body's part of the NTC majorant, m
    std::uint32_t first = 0;      ///< its members are member_index[first, last)
    std::uint32_t last = 0;
  };

  /// The bodies of `tracker` whose members all lie in one bin of the sorted `parcels`.
  void build(const particles::Parcels& parcels, const agglomeration::AgglomerateTracker& tracker,
             const agglomeration::TrackingParams& params);

  /// Per parcel (sorted index): its body, or NONE.
  std::span<const std::uint32_t> bodyOf() const { return m_body_of; }
  const Body& body(std::uint32_t b) const { return m_bodies[b]; }
  /// Parcel indices of the members of `body`.
  std::span<const std::uint32_t> members(const Body& body) const {
    return {m_member_index.data() + body.first, body.last - body.first};
  }
  bool empty() const { return m_bodies.empty(); }
  /// Whether the parcel with this id belongs to a body of the table (ids of live parcels).
  bool inBody(std::uint64_t id) const {
    return !m_bodies.empty() && m_body_of[m_index_of_id[static_cast<std::size_t>(id)]] != NONE;
  }

 private:
  std::vector<std::uint32_t> m_body_of;
  std::vector<Body> m_bodies;
  std::vector<std::uint32_t> m_member_index;
  std::vector<std::uint32_t> m_index_of_id;    ///< parcel index by id (ids are dense counters)
  std::vector<agglomeration::ParcelId> m_ids;  ///< tracker.agglomerates() buffers, reused
  std::vector<std::size_t> m_offsets;
};

}  // namespace riser::dsmc
