#include "agglomeration/AgglomerateTracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Config.hpp"
#include "core/Hdf5.hpp"

namespace riser::agglomeration {

TrackingParams TrackingParams::fromYaml(const core::Node& agglomeration_section) {
  const core::Node s = agglomeration_section.child("tracking");
  TrackingParams p;
  p.enabled = s.flag("enabled", p.enabled, "record agglomerate bonds (parcel ids)");
  p.move_as_one_body =
      s.flag("move_as_one_body", p.move_as_one_body,
             "bonded parcels move and collide as one body with combined mass and fractal diameter");
  p.fractal_dimension =
      s.number("fractal_dimension", p.fractal_dimension, core::Range{1.0, 3.0, false, false},
               "D_f in d_eff = d (N/k_f)^(1/D_f) (DLCA: 1.8)");
  p.fractal_prefactor = s.number("fractal_prefactor", p.fractal_prefactor, core::Range::positive(),
                                 "k_f in d_eff = d (N/k_f)^(1/D_f) (DLCA: 1.3)");
  p.break_separation = s.number("break_separation", p.break_separation, core::Range::nonNegative(),
                                "a bond breaks when its parcels are farther apart than this many collision "
                                "sub-cell diagonals (0: never)");
  return p;
}

AgglomerateBody fractalBody(const TrackingParams& p, double d, double m, std::size_t n) {
  if (n <= 1) return {m, d};
  const double count = static_cast<double>(n);
  // n = k_f (R_g/a)^{D_f}  =>  2 R_g = d (n/k_f)^{1/D_f}  (Sorensen 2001, Eq. 1)
  return {count * m, d * std::pow(count / p.fractal_prefactor, 1.0 / p.fractal_dimension)};
}

AgglomerateTracker::Slot AgglomerateTracker::slotOf(ParcelId id) {
  if (const Slot* found = findSlot(id)) return *found;
  if (id < 0) throw std::invalid_argument("AgglomerateTracker: parcel ids must be non-negative");
  Slot s;
  if (!m_free.empty()) {
    s = m_free.back();
    m_free.pop_back();
  } else {
    s = static_cast<Slot>(m_id.size());
    m_id.push_back(id);
    m_live.push_back(true);
    m_bonds.emplace_back();
    m_sets.add();
    m_min_id.push_back(id);
  }
  m_id[s] = id;
  m_live[s] = true;
  if (s < m_anchored.size()) m_anchored[s] = 0;  // a new parcel: not at the last full check
  m_sets.makeSingleton(s);
  m_min_id[s] = id;
  if (m_slot_of_id.size() <= static_cast<std::size_t>(id))
    m_slot_of_id.resize(static_cast<std::size_t>(id) + 1, NO_SLOT);
  m_slot_of_id[static_cast<std::size_t>(id)] = s;
  setTrackedBit(id, true);
  ++m_parcels;
  return s;
}

void AgglomerateTracker::addParcel(ParcelId id) { slotOf(id); }

void AgglomerateTracker::release(ParcelId id) {
  const Slot* found = findSlot(id);
  if (found == nullptr || m_bonds[*found].empty()) return;
  const Slot s = *found;
  for (const Slot partner : m_bonds[s]) {
    auto& list = m_bonds[partner];
    list.erase(std::find(list.begin(), list.end(), s));
    --m_bond_count;
  }
  m_bonds[s].clear();  // keeps capacity: steady state allocates nothing
  m_stale = true;
}

void AgglomerateTracker::removeParcel(ParcelId id) {
  const Slot* found = findSlot(id);
  if (found == nullptr) return;
  const Slot s = *found;
  release(id);
  m_live[s] = false;
  m_slot_of_id[static_cast<std::size_t>(id)] = NO_SLOT;
  setTrackedBit(id, false);
  --m_parcels;
  m_free.push_back(s);
  // No stale mark needed: a parcel without bonds is its own singleton root once release()
  // has marked any component it belonged to stale.
}

bool AgglomerateTracker::bond(ParcelId a, ParcelId b) {
  if (a == b) return false;
  const Slot sa = slotOf(a);
  const Slot sb = slotOf(b);
  auto& la = m_bonds[sa];
  if (std::find(la.begin(), la.end(), sb) != la.end()) return false;
  la.push_back(sb);
  m_bonds[sb].push_back(sa);
  ++m_bond_count;
  if (m_skin_ready) m_watch.emplace_back(std::min(sa, sb), std::max(sa, sb));  // made since the full check
  if (!m_stale) unite(sa, sb);  // a stale structure is rebuilt from the lists anyway
  return true;
}

BondChange AgglomerateTracker::recordCollision(ParcelId a, ParcelId b, Outcome outcome) {
  if (outcome == Outcome::Agglomerate)
    return bond(a, b) ? BondChange::NewBond : BondChange::BondedRecollision;
  addParcel(a);
  addParcel(b);
  release(a);  // rebounded: both parcels leave their agglomerates
  release(b);
  return BondChange::Released;
}

void AgglomerateTracker::unite(Slot a, Slot b) const {
  const core::UnionFind::Union u = m_sets.unite(a, b);
  if (u.joined()) m_min_id[u.root] = std::min(m_min_id[u.root], m_min_id[u.absorbed]);
}

void AgglomerateTracker::rebuild() const {
  m_sets.reset(m_id.size());
  for (Slot s = 0; s < m_id.size(); ++s) m_min_id[s] = m_id[s];
  for (Slot s = 0; s < m_id.size(); ++s) {
    if (!m_live[s]) continue;
    for (const Slot t : m_bonds[s])
      if (s < t) unite(s, t);
  }
  m_stale = false;
}

AgglomerateTracker::Slot AgglomerateTracker::root(Slot s) const {
  if (m_stale) rebuild();
  return m_sets.find(s);
}

std::int64_t AgglomerateTracker::agglomerateId(ParcelId id) const {
  const Slot* s = findSlot(id);
  if (s == nullptr) return -1;
  const Slot r = root(*s);
  return m_sets.setSize(r) > 1 ? m_min_id[r] : -1;
}

std::size_t AgglomerateTracker::agglomerateSize(ParcelId id) const {
  const Slot* s = findSlot(id);
  return s == nullptr ? 0 : m_sets.setSize(root(*s));
}

std::vector<std::size_t> AgglomerateTracker::sizeHistogram() const {
  if (m_stale) rebuild();
  std::vector<std::size_t> hist;
  for (Slot s = 0; s < m_id.size(); ++s) {
    if (!m_live[s] || m_sets.find(s) != s) continue;
    const std::size_t a = m_sets.setSize(s);
    if (hist.size() <= a) hist.resize(a + 1, 0);
    ++hist[a];
  }
  return hist;
}

AgglomerateStatistics AgglomerateTracker::statistics() const {
  return agglomerateStatistics(sizeHistogram());
}

}  // namespace riser::agglomeration

namespace riser::agglomeration {

void AgglomerateTracker::agglomerates(std::vector<ParcelId>& ids, std::vector<std::size_t>& offsets) const {
  if (m_stale) rebuild();
  m_scratch.clear();
  for (Slot s = 0; s < m_id.size(); ++s) {
    if (!m_live[s]) continue;
    const Slot r = m_sets.find(s);
    if (m_sets.setSize(r) > 1) m_scratch.emplace_back(m_min_id[r], m_id[s]);
  }
  std::sort(m_scratch.begin(), m_scratch.end());
  ids.clear();
  offsets.clear();
  for (std::size_t k = 0; k < m_scratch.size(); ++k) {
    if (k == 0 || m_scratch[k].first != m_scratch[k - 1].first) offsets.push_back(ids.size());
    ids.push_back(m_scratch[k].second);
  }
  offsets.push_back(ids.size());
}

std::vector<std::pair<ParcelId, ParcelId>> AgglomerateTracker::bonds() const {
  std::vector<std::pair<ParcelId, ParcelId>> out;
  out.reserve(m_bond_count);
  for (Slot s = 0; s < m_bonds.size(); ++s) {
    if (!m_live[s]) continue;
    for (Slot t : m_bonds[s]) {
      if (m_id[s] < m_id[t]) out.emplace_back(m_id[s], m_id[t]);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void AgglomerateTracker::reorder(std::span<const ParcelId> ids) {
  std::vector<Slot> new_of_old(m_id.size(), NO_SLOT), old_of_new;
  old_of_new.reserve(m_parcels);
  const auto take = [&](Slot old) {
    if (new_of_old[old] != NO_SLOT) return;
    new_of_old[old] = static_cast<Slot>(old_of_new.size());
    old_of_new.push_back(old);
  };
  for (const ParcelId id : ids)
    if (const Slot* s = findSlot(id)) take(*s);
  for (Slot s = 0; s < m_id.size(); ++s)
    if (m_live[s]) take(s);
  const std::size_t n = old_of_new.size();
  std::vector<ParcelId> id(n);
  std::vector<std::vector<Slot>> bonds(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Slot old = old_of_new[k];
    id[k] = m_id[old];
    bonds[k].reserve(m_bonds[old].size());  // allocated in the new order: contiguous
    for (const Slot t : m_bonds[old]) bonds[k].push_back(new_of_old[t]);
  }
  for (std::size_t k = 0; k < n; ++k) m_slot_of_id[static_cast<std::size_t>(id[k])] = static_cast<Slot>(k);
  m_id = std::move(id);
  m_bonds = std::move(bonds);
  m_live.assign(n, true);
  m_free.clear();
  m_sets.reset(n);
  m_min_id.resize(n);
  m_stale = true;
  m_skin_ready = false;  // slots renumbered: the next breakBondsLongerThan checks every bond
}

bool AgglomerateTracker::unbond(Slot s, Slot t) {
  auto& a = m_bonds[s];
  const auto it = std::find(a.begin(), a.end(), t);
  if (it == a.end()) return false;
  *it = a.back();  // order of a bond list does not matter
  a.pop_back();
  auto& b = m_bonds[t];
  b.erase(std::find(b.begin(), b.end(), s));
  --m_bond_count;
  m_stale = true;
  return true;
}

void AgglomerateTracker::save(hid_t group) const {
  std::vector<std::uint64_t> a, b;
  for (const auto& [i, j] : bonds()) {
    a.push_back(i);
    b.push_back(j);
  }
  core::h5::writeCounts(group, "a", a);
  core::h5::writeCounts(group, "b", b);
}

void AgglomerateTracker::restore(hid_t group) {
  const auto a = core::h5::readCounts(group, "a"), b = core::h5::readCounts(group, "b");
  for (std::size_t k = 0; k < a.size(); ++k) bond(static_cast<ParcelId>(a[k]), static_cast<ParcelId>(b[k]));
}
}  // namespace riser::agglomeration
