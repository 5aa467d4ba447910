#include "dsmc/BodyTable.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/Constants.hpp"

namespace riser::dsmc {

void BodyTable::build(const particles::Parcels& parcels, const agglomeration::AgglomerateTracker& tracker,
                      const agglomeration::TrackingParams& params) {
  m_bodies.clear();
  m_member_index.clear();
  m_body_of.assign(parcels.size(), NONE);
  tracker.agglomerates(m_ids, m_offsets);
  if (m_ids.empty()) return;
  const auto id = parcels.id();
  m_index_of_id.resize(parcels.nextId());  // every tracked id is a live parcel: no fill needed
  for (std::size_t k = 0; k < parcels.size(); ++k) m_index_of_id[id[k]] = static_cast<std::uint32_t>(k);
  const auto d = parcels.diameter(), rho = parcels.density();
  for (std::size_t a = 0; a + 1 < m_offsets.size(); ++a) {
    Body body;
    body.first = static_cast<std::uint32_t>(m_member_index.size());
    bool one_bin = true;
    double d_sum = 0.0;
    for (std::size_t q = m_offsets[a]; q < m_offsets[a + 1]; ++q) {
      const std::uint32_t k = m_index_of_id[static_cast<std::size_t>(m_ids[q])];
      if (k >= parcels.size() ||
          id[k] != static_cast<std::uint64_t>(m_ids[q]))  // cheap guard: ids must be live
        throw std::logic_error("BodyTable: tracked parcel " + std::to_string(m_ids[q]) +
                               " is not in the domain");
      m_member_index.push_back(k);
      one_bin = one_bin && parcels.binOf(k) == parcels.binOf(m_member_index[body.first]);
      d_sum += d[k];
      body.mass += core::sphereMass(d[k], rho[k]);  // the mass SubcellCollider gives a single parcel
    }
    body.last = static_cast<std::uint32_t>(m_member_index.size());
    if (!one_bin) {  // not gathered yet: its members collide as single parcels this step
      m_member_index.resize(body.first);
      continue;
    }
    const std::size_t n = body.last - body.first;
    body.count = static_cast<double>(n);
    body.diameter =
        agglomeration::fractalBody(params, d_sum / body.count, body.mass / body.count, n).diameter;
    body.bound_diameter = body.diameter / std::sqrt(body.count);
    for (std::uint32_t q = body.first; q < body.last; ++q)
      m_body_of[m_member_index[q]] = static_cast<std::uint32_t>(m_bodies.size());
    m_bodies.push_back(body);
  }
}

}  // namespace riser::dsmc
