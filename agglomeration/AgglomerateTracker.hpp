#pragma once
/// \file Which parcels form agglomerates: bonds recorded by agglomerating collisions, broken by
/// rebounds, with union-find membership (amortised O(alpha(N)) per bond or query).
///
/// Operations on the bond graph (docs/agglomeration.md, "Tracking"):
///  - bond: an agglomerating collision of parcels a, b records the bond a-b.
///  - release: a rebounding collision breaks every bond of both colliding parcels: in seed
///    000's model an agglomerate is parcels moving with a common velocity, and a rebound gives
///    the parcel a velocity of its own, i.e. it has separated from its partners. (With
///    move_as_one_body a body rebounds whole, and dsmc::DsmcStep releases none of its members.)
///  - removeParcel: a parcel that leaves the domain takes its bonds with it.
///  - break stretched bonds: a bond breaks when its two parcels are farther apart than
///    `break_separation` collision sub-cell diagonals (breakBondsLongerThan, called by
///    dsmc::DsmcStep::breakStretchedBonds once per gas step): DSMC pairs only parcels of one
///    sub-cell, so parcels that have drifted further apart no longer stand for particles in
///    contact.
/// Membership is the connected components of the bond graph. Adding a bond unites two
/// components in place; breaking bonds only marks the union-find stale, and the next query
/// rebuilds it from the bond lists in O(B alpha(N)).

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include <omp.h>

#include "agglomeration/AgglomerateStatistics.hpp"
#include "agglomeration/CollisionRule.hpp"
#include "core/UnionFind.hpp"

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

/// Parcel identity as used by particles::Parcels (stable over the parcel's life). Non-negative; the
/// tracker's id index takes 4 bytes per id up to the largest one seen.
using ParcelId = std::int64_t;

/// The `agglomeration.tracking` section.
struct TrackingParams {
  bool enabled = true;             ///< record bonds at all
  bool move_as_one_body = false;   ///< bonded parcels move as one body (particles::AgglomerateMotion)
  double fractal_dimension = 1.8;  ///< D_f (DLCA, Sorensen 2001)
  double fractal_prefactor = 1.3;  ///< k_f (DLCA, Sorensen 2001)
  double break_separation = 1.0;   ///< stretched-bond length, in sub-cell diagonals (0: never)
  /// Reads `tracking: {enabled, move_as_one_body, fractal_dimension, fractal_prefactor,
  /// break_separation}` from the agglomeration section.
  static TrackingParams fromYaml(const core::Node& agglomeration_section);
};

/// Mass and diameter of an agglomerate of n primaries moving as one body.
struct AgglomerateBody {
  double mass = 0.0;      ///< n m_1, kg
  double diameter = 0.0;  ///< d_eff, m
};

/// d_eff = d (n/k_f)^{1/D_f}, the gyration diameter from the fractal scaling
/// n = k_f (R_g/a)^{D_f} (Forrest & Witten 1979; Sorensen, Aerosol Sci. Technol. 35 (2001) 648),
/// and d for n = 1. Mass n m_1. The caller decides when to use it (move_as_one_body).
AgglomerateBody fractalBody(const TrackingParams& params, double primary_diameter, double primary_mass,
                            std::size_t n);

/// What one accepted collision did to the bond graph (recordCollision). Bonded parcels drift
/// to slightly different gas velocities and collide again with a tiny normal speed, which a
/// rule sticks; that re-collision is no agglomerating collision, as the bond exists already
/// (issue #18 item 6).
enum class BondChange : std::uint8_t {
  Released,           ///< rebounded: both parcels' bonds are broken
  NewBond,            ///< stuck, and the pair held no direct bond: the bond was made
  BondedRecollision,  ///< stuck, and the pair held a direct bond already: nothing changed
};

/// Bond graph of parcels with union-find membership.
class AgglomerateTracker {
 public:
  /// Registers a (single) parcel; a no-op if it is known. Collisions register unknown ids too.
  void addParcel(ParcelId id);
  /// The parcel leaves the domain: its bonds break and it is forgotten.
  void removeParcel(ParcelId id);
  /// One accepted collision: bond() if it agglomerated, release() both parcels if it
  /// rebounded; says which of the three it was. A new bond may join two agglomerates or close
  /// a loop inside one: telling those apart needs the membership, which a rebound leaves to
  /// be rebuilt (O(bonds)), so it is not done per collision.
  BondChange recordCollision(ParcelId a, ParcelId b, Outcome outcome);
  /// Records the bond a-b; returns false, changing nothing, when it exists already or a == b.
  bool bond(ParcelId a, ParcelId b);
  /// Checkpoint: the bond list (datasets a, b of `group`); restore() bonds them again, in order.
  void save(hid_t group) const;
  void restore(hid_t group);
  /// Breaks every bond of the parcel (a rebound).
  void release(ParcelId id);

  /// Agglomerate id of the parcel: the smallest parcel id in its agglomerate (independent of
  /// the order bonds were made), or -1 for a single parcel or an unknown id.
  std::int64_t agglomerateId(ParcelId id) const;
  /// Number of parcels in the parcel's agglomerate (1 when single).
  std::size_t agglomerateSize(ParcelId id) const;
  /// eta (seed 002 "agglomeration rate", seed 004 N_agg/N_tot), the number of agglomerates,
  /// the largest and mean size and P(A) (seed 002 Eq. 22) over the tracked parcels.
  AgglomerateStatistics statistics() const;
  std::size_t parcelCount() const { return m_parcels; }
  std::size_t bondCount() const { return m_bond_count; }
  /// Members of every agglomerate (A >= 2) in CSR form: agglomerate a is
  /// ids[offsets[a] .. offsets[a+1]), members ascending, agglomerates by smallest id, so the
  /// order is independent of the history of the bond graph. Buffers are reused.
  void agglomerates(std::vector<ParcelId>& ids, std::vector<std::size_t>& offsets) const;
  using Point = std::array<double, 2>;
  /// Breaks every bond whose ends satisfy stretched(p, q), which must be symmetric
  /// (it is called from both ends); returns how many. `ids` lists every tracked parcel (in
  /// any order: the caller's storage order is the fast one) and position_at(k) is the
  /// position of ids[k]. Positions are gathered per slot first, so a bond costs one memory
  /// access. The check runs on OpenMP threads and the removal serially in slot order, so the
  /// outcome does not depend on the thread count.
  /// slot_hints (optional, one per id): the caller's cache of each parcel's slot, from the
  /// last call; any value is allowed, wrong ones are detected and corrected, so only speed
  /// depends on it. The id -> slot table is a cache miss per parcel (ids are scattered in
  /// the caller's order) where a hint reads the slot's id, and slots follow that order.
  template <class Ids, class PositionAt, class Stretched>
  std::size_t breakStretchedBonds(const Ids& ids, PositionAt&& position_at, Stretched&& stretched,
                           std::span<std::uint32_t> slot_hints = {});
  /// Breaking stretched bonds for a distance: breaks exactly the bonds breakStretchedBonds would with stretched =
  /// distance2(p, q) > limit^2, where distance2 is the square of a metric (the triangle
  /// inequality holds; minimum image across periodic sides qualifies). Cheaper when called
  /// every step: a full check also lists the bonds longer than limit - skin (skin = limit / 4)
  /// and stores every parcel's position; until some parcel has moved skin / 2 from it, only
  /// those bonds and the bonds made since can reach the limit (a bond no longer than
  /// limit - skin grows by at most the two ends' displacements), so only they are checked.
  template <class Ids, class PositionAt, class Distance2>
  std::size_t breakBondsLongerThan(const Ids& ids, PositionAt&& position_at, Distance2&& distance2,
                                   double limit, std::span<std::uint32_t> slot_hints = {});
  /// Full checks breakBondsLongerThan has made so far (the rest checked the watch list).
  std::size_t fullBondChecks() const { return m_full_checks; }
  /// Renumbers the internal slots in the order of `ids` (tracked parcels missing from it go
  /// last) and lays the bond lists out afresh in that order. Given the caller's storage order
  /// (sorted by cell), bonded parcels, which are near each other in space, become near each
  /// other in memory, which is what breakStretchedBonds's cost is made of. No result changes.
  void reorder(std::span<const ParcelId> ids);
  /// Every bond once, as (smaller id, larger id), sorted (for checkpoints: bond() them again).
  std::vector<std::pair<ParcelId, ParcelId>> bonds() const;

 private:
  using Slot = std::uint32_t;
  Slot slotOf(ParcelId id);                  ///< registers when unknown
  const Slot* findSlot(ParcelId id) const {  ///< nullptr when untracked
    if (!tracked(id)) return nullptr;  // the bitmap first: an untracked id costs no slot-table miss
    const Slot* s = &m_slot_of_id[static_cast<std::size_t>(id)];
    return *s == NO_SLOT ? nullptr : s;
  }
  Slot root(Slot s) const;  ///< find with path halving; rebuilds if stale
  void unite(Slot a, Slot b) const;  ///< joins the sets and their smallest ids
  void rebuild() const;
  /// Histogram N_a(A) of component sizes over live parcels.
  std::vector<std::size_t> sizeHistogram() const;

  /// Whether `id` has a slot: one bit per id, the same answer as findSlot() != nullptr from
  /// a table 32 times smaller (40 kB at 3.2e5 ids: cache-resident). findSlot() asks it first:
  /// gatherPoints looks up every untracked parcel every gas step, and the slot-table load of
  /// each missed the cache (perf: 65 % of gatherPoints on that load).
  bool tracked(ParcelId id) const {
    const auto u = static_cast<std::size_t>(id);
    return id >= 0 && (u >> 6) < m_tracked_bits.size() && ((m_tracked_bits[u >> 6] >> (u & 63)) & 1u) != 0;
  }
  void setTrackedBit(ParcelId id, bool on) {
    const auto u = static_cast<std::size_t>(id);
    if ((u >> 6) >= m_tracked_bits.size()) m_tracked_bits.resize((u >> 6) + 1, 0);
    const std::uint64_t bit = std::uint64_t{1} << (u & 63);
    m_tracked_bits[u >> 6] = on ? (m_tracked_bits[u >> 6] | bit) : (m_tracked_bits[u >> 6] & ~bit);
  }

  static constexpr Slot NO_SLOT = ~Slot{0};
  /// Slot of each parcel id, NO_SLOT when untracked. Dense: dsmc/ and dem/ number parcels
  /// 0, 1, 2, ..., and a lookup here is on every collision and every label query.
  std::vector<Slot> m_slot_of_id;
  std::vector<std::uint64_t> m_tracked_bits;  ///< bit id: m_slot_of_id[id] != NO_SLOT (tracked())
  std::size_t m_parcels = 0;               ///< tracked parcels
  std::vector<ParcelId> m_id;              ///< per slot
  std::vector<bool> m_live;                ///< per slot
  std::vector<std::vector<Slot>> m_bonds;  ///< per slot: bonded partners (capacity reused)
  std::vector<Slot> m_free;                ///< recycled slots
  std::size_t m_bond_count = 0;
  // Union-find over slots; mutable because queries compress paths and rebuild lazily.
  mutable core::UnionFind m_sets;
  mutable std::vector<ParcelId> m_min_id;  ///< smallest member id at roots
  mutable bool m_stale = false;
  mutable std::vector<std::pair<ParcelId, ParcelId>> m_scratch;  ///< (root min id, id) for agglomerates()
  std::vector<Point> m_point;                                    ///< per slot, scratch of breakStretchedBonds
  std::vector<std::uint8_t> m_flagged;  ///< per slot: has a stretched bond (breakStretchedBonds)
  // breakBondsLongerThan's state since its last full check (m_skin_ready).
  bool m_skin_ready = false;
  double m_skin_limit = 0.0;
  std::vector<Point> m_anchor;                 ///< per slot: position at the full check
  std::vector<std::uint8_t> m_anchored;        ///< per slot: m_anchor is this parcel's
  std::vector<std::pair<Slot, Slot>> m_watch;  ///< bonds that may reach the limit
  /// Per thread, during a full check: one entry per bond end of its slots, the first
  /// m_watch_listed[t] of them listed.
  std::vector<std::vector<std::pair<Slot, Slot>>> m_watch_parts;
  std::vector<std::size_t> m_watch_listed;
  std::size_t m_full_checks = 0;

  /// Pass 1 of breaking stretched bonds: m_point[slot] = the position of every tracked parcel.
  template <class Ids, class PositionAt>
  void gatherPoints(const Ids& ids, PositionAt&& position_at, std::span<std::uint32_t> slot_hints);
  /// Removes the bonds of flagged slots that satisfy stretched (serially, in slot order).
  template <class Stretched>
  std::size_t removeFlagged(Stretched&& stretched);
  /// Breaks the bond s-t if there is one; returns whether there was.
  bool unbond(Slot s, Slot t);
};

template <class Ids, class PositionAt>
void AgglomerateTracker::gatherPoints(const Ids& ids, PositionAt&& position_at,
                                      std::span<std::uint32_t> slot_hints) {
  const auto n = static_cast<std::int64_t>(std::size(ids));
  const bool hinted = !slot_hints.empty();
  if (hinted && slot_hints.size() != std::size(ids))
    throw std::invalid_argument("AgglomerateTracker: one slot hint per id");
  m_point.resize(m_bonds.size());
  std::size_t found = 0;
#pragma omp parallel for schedule(static) reduction(+ : found)
  for (std::int64_t k = 0; k < n; ++k) {
    const auto id = static_cast<ParcelId>(ids[k]);
    Slot s = hinted ? slot_hints[static_cast<std::size_t>(k)] : NO_SLOT;
    if (s >= m_id.size() || m_id[s] != id || !m_live[s]) {  // no hint, or a stale one
      const Slot* f = findSlot(id);
      s = f ? *f : NO_SLOT;
      if (hinted) slot_hints[static_cast<std::size_t>(k)] = s;
    }
    if (s != NO_SLOT) {
      m_point[s] = position_at(k);
      ++found;
    }
  }
  if (found != m_parcels)
    throw std::logic_error("AgglomerateTracker: breaking stretched bonds needs the position of every tracked parcel");
}

template <class Stretched>
std::size_t AgglomerateTracker::removeFlagged(Stretched&& stretched) {
  std::size_t broken = 0;
  for (Slot s = 0; s < m_bonds.size(); ++s) {
    if (!m_flagged[s]) continue;
    auto& list = m_bonds[s];
    for (std::size_t k = 0; k < list.size();) {
      const Slot t = list[k];
      if (s < t && stretched(m_point[s], m_point[t])) {
        auto& other = m_bonds[t];
        other.erase(std::find(other.begin(), other.end(), s));
        list[k] = list.back();  // order of a bond list does not matter
        list.pop_back();
        --m_bond_count;
        ++broken;
        m_stale = true;
      } else {
        ++k;
      }
    }
  }
  return broken;
}

template <class Ids, class PositionAt, class Stretched>
std::size_t AgglomerateTracker::breakStretchedBonds(const Ids& ids, PositionAt&& position_at, Stretched&& stretched,
                                             std::span<std::uint32_t> slot_hints) {
  gatherPoints(ids, position_at, slot_hints);
  const auto slots = static_cast<std::int64_t>(m_bonds.size());
  m_flagged.assign(m_bonds.size(), 0);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < slots; ++s) {
    if (!m_live[s]) continue;
    // Both ends of a bond flag it, so no s < t test: that branch is a coin toss the CPU
    // mispredicts, and it cost more than the distance check it saved.
    bool any = false;
    for (const Slot t : m_bonds[s]) any |= stretched(m_point[s], m_point[t]);
    m_flagged[s] = any;
  }
  return removeFlagged(stretched);
}

template <class Ids, class PositionAt, class Distance2>
std::size_t AgglomerateTracker::breakBondsLongerThan(const Ids& ids, PositionAt&& position_at,
                                                     Distance2&& distance2, double limit,
                                                     std::span<std::uint32_t> slot_hints) {
  gatherPoints(ids, position_at, slot_hints);
  const double skin = 0.25 * limit, limit2 = limit * limit;
  const auto slots = static_cast<std::int64_t>(m_bonds.size());
  const auto stretched = [&](const Point& p, const Point& q) { return distance2(p, q) > limit2; };
  bool full = !m_skin_ready || limit != m_skin_limit;
  if (!full) {
    // Largest squared displacement since the full check (max: exact in any order). Slots
    // added since are not anchored; all their bonds are new, so on the watch list.
    const auto anchored = std::min(slots, static_cast<std::int64_t>(m_anchored.size()));
    double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved2)
    for (std::int64_t s = 0; s < anchored; ++s)
      if (m_live[s] && m_anchored[s]) moved2 = std::max(moved2, distance2(m_point[s], m_anchor[s]));
    full = moved2 > 0.25 * skin * skin;
  }
  if (!full) {
    std::size_t broken = 0;
    for (const auto& [s, t] : m_watch)
      if (m_live[s] && m_live[t] && stretched(m_point[s], m_point[t]) && unbond(s, t)) ++broken;
    return broken;
  }
  // Full check: breakStretchedBonds's passes, listing on the way the bonds longer than limit -
  // skin (each thread over its own slot range, joined in thread order: slot order). The list
  // is written without a branch (an entry per bond end, kept when it qualifies): a branch on
  // a distance test would be mispredicted at every listed bond (measured: 1.5x the pass).
  const double watch2 = (limit - skin) * (limit - skin);
  m_flagged.assign(m_bonds.size(), 0);
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num()),
               threads = static_cast<std::size_t>(omp_get_num_threads());
#pragma omp single
    {
      m_watch_parts.resize(threads);
      m_watch_listed.assign(threads, 0);
    }
    const auto lo = static_cast<std::int64_t>(static_cast<std::size_t>(slots) * t / threads);
    const auto hi = static_cast<std::int64_t>(static_cast<std::size_t>(slots) * (t + 1) / threads);
    auto& part = m_watch_parts[t];
    std::size_t ends = 0;
    for (std::int64_t s = lo; s < hi; ++s) ends += m_bonds[s].size();
    if (part.size() < ends) part.resize(ends);  // never shrunk: no allocation once grown
    std::size_t listed = 0;
    for (std::int64_t s = lo; s < hi; ++s) {
      if (!m_live[s]) continue;
      bool any = false;
      for (const Slot u : m_bonds[s]) {
        const double d2 = distance2(m_point[s], m_point[u]);
        any |= d2 > limit2;
        part[listed] = {static_cast<Slot>(s), u};
        listed += (d2 > watch2) & (static_cast<Slot>(s) < u);
      }
      m_flagged[s] = any;
    }
    m_watch_listed[t] = listed;
  }
  m_watch.clear();
  for (std::size_t t = 0; t < m_watch_parts.size(); ++t)
    m_watch.insert(m_watch.end(), m_watch_parts[t].begin(),
                   m_watch_parts[t].begin() + static_cast<std::ptrdiff_t>(m_watch_listed[t]));
  const std::size_t broken = removeFlagged(stretched);
  m_anchor.swap(m_point);  // gatherPoints rewrites every live slot of m_point next time
  m_anchored.assign(m_bonds.size(), 0);
  for (Slot s = 0; s < m_bonds.size(); ++s) m_anchored[s] = m_live[s];
  m_skin_ready = true;
  m_skin_limit = limit;
  ++m_full_checks;
  return broken;
}

}  // namespace riser::agglomeration
