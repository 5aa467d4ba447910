// The checkpoint of the DEM step (DemStep::save / restore, declared in DemStep.hpp): the
// particles with their spins, the forces held for the next half-kick, the contact list with
// its tangential springs, the counters, the balance, the clock and the Lees-Edwards images.
#include <array>
#include <stdexcept>
#include <utility>

#include "core/Hdf5.hpp"
#include "dem/DemStep.hpp"

namespace riser::dem {

template <class Self>
auto DemStep::sideFields(Self& s) {
  return std::array{std::pair{"omega_x", &s.m_ox}, std::pair{"omega_y", &s.m_oy}, std::pair{"omega_z", &s.m_oz},
                    std::pair{"force_x", &s.m_fx}, std::pair{"force_y", &s.m_fy}, std::pair{"force_z", &s.m_fz},
                    std::pair{"torque_x", &s.m_tx}, std::pair{"torque_y", &s.m_ty}, std::pair{"torque_z", &s.m_tz},
                    std::pair{"external_x", &s.m_ext_x}, std::pair{"external_y", &s.m_ext_y}};
}

void DemStep::save(hid_t group) const {
  namespace h5 = core::h5;
  m_parcels.save(h5::group(group, "parcels").id());
  const h5::Handle side = h5::group(group, "particle_state");
  for (const auto& [name, field] : sideFields(*this)) h5::writeArray(side.id(), name, *field, {field->size()}, "SI");
  // Contacts: ids and flags as counts, springs, forces and torques as n x 3 arrays.
  const std::size_t n = m_contacts.size();
  std::vector<std::uint64_t> a(n), b(n), i(n), j(n), flags(n);
  std::vector<double> xi(3 * n), force(3 * n), torque(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = m_contacts[k];
    a[k] = c.a, b[k] = c.b, i[k] = c.i, j[k] = c.j;
    flags[k] = (c.touching ? 1u : 0u) | (c.bonded ? 2u : 0u) | (c.fresh ? 4u : 0u) | (c.collided ? 8u : 0u);
    for (int d = 0; d < 3; ++d) xi[3 * k + d] = c.xi[d], force[3 * k + d] = c.force[d], torque[3 * k + d] = c.torque[d];
  }
  const h5::Handle contacts = h5::group(group, "contacts");
  for (const auto& [name, values] : {std::pair{"a", &a}, {"b", &b}, {"i", &i}, {"j", &j}, {"flags", &flags}})
    h5::writeCounts(contacts.id(), name, *values);
  h5::writeArray(contacts.id(), "spring", xi, {n, 3}, "m");
  h5::writeArray(contacts.id(), "force", force, {n, 3}, "N");
  h5::writeArray(contacts.id(), "torque", torque, {n, 3}, "N");
  const h5::Handle counters = h5::group(group, "counters");
  h5::writeCounts(counters.id(), "collisions", m_counters.collisions);
  h5::writeCounts(counters.id(), "new_bonds", m_counters.new_bonds);
  h5::writeCounts(counters.id(), "bonded_recollisions", m_counters.bonded_recollisions);
  h5::writeCounts(counters.id(), "contact_steps", m_counters.contact_steps);
  h5::writeCounts(counters.id(), "parcel_steps", m_counters.parcel_steps);
  h5::setCount(counters.id(), "total_collisions", m_counters.total_collisions);
  h5::setCount(counters.id(), "total_new_bonds", m_counters.total_new_bonds);
  h5::setCount(counters.id(), "total_bonded_recollisions", m_counters.total_bonded_recollisions);
  h5::setCount(counters.id(), "total_wall_collisions", m_counters.total_wall_collisions);
  h5::setCount(counters.id(), "total_obstacle_collisions", m_counters.total_obstacle_collisions);
  h5::setCount(counters.id(), "total_contact_steps", m_counters.total_contact_steps);
  m_balance.save(group);
  h5::setAttribute(group, "time", m_time);
  h5::setCount(group, "particle_steps", m_step);
  h5::setCount(group, "forces_valid", m_forces_valid ? 1 : 0);
  h5::setCount(group, "wall_sides", 6);  // WALL_KEY leaves room for six walls (issue #19)
  if (m_shear) {  // the images' offset and the crossing counts: a restart continues both
    h5::setAttribute(group, "lees_edwards_offset", m_shear->offset());
    h5::setCount(group, "lees_edwards_up", m_crossings.up);
    h5::setCount(group, "lees_edwards_down", m_crossings.down);
  }
}

void DemStep::restore(hid_t group) {
  namespace h5 = core::h5;
  m_parcels.restore(h5::openGroup(group, "parcels").id(), 0.5 * m_setup.grid.depth);
  m_list.invalidate();  // rebuilt at the next step; it changes no result (NeighbourList.hpp)
  m_sparse = false;     // the restored forces are dense
  const h5::Handle side = h5::openGroup(group, "particle_state");
  for (const auto& [name, field] : sideFields(*this)) *field = h5::readArray(side.id(), name).data;
  m_max_diameter = 0.0;
  for (double d : m_parcels.diameter()) m_max_diameter = std::max(m_max_diameter, d);
  const h5::Handle contacts = h5::openGroup(group, "contacts");
  const auto a = h5::readCounts(contacts.id(), "a"), b = h5::readCounts(contacts.id(), "b");
  const auto i = h5::readCounts(contacts.id(), "i"), j = h5::readCounts(contacts.id(), "j");
  const auto flags = h5::readCounts(contacts.id(), "flags");
  const auto xi = h5::readArray(contacts.id(), "spring").data, force = h5::readArray(contacts.id(), "force").data,
             torque = h5::readArray(contacts.id(), "torque").data;
  m_contacts.assign(a.size(), Contact{});
  for (std::size_t k = 0; k < a.size(); ++k) {
    Contact& c = m_contacts[k];
    c.a = a[k], c.b = b[k];
    c.i = static_cast<std::uint32_t>(i[k]), c.j = static_cast<std::uint32_t>(j[k]);
    c.touching = flags[k] & 1u, c.bonded = flags[k] & 2u, c.fresh = flags[k] & 4u, c.collided = flags[k] & 8u;
    for (int d = 0; d < 3; ++d) c.xi[d] = xi[3 * k + d], c.force[d] = force[3 * k + d], c.torque[d] = torque[3 * k + d];
  }
  // Written before the front and back walls existed: wall keys then counted four sides from
  // ~0 - 3. The same sides are now two keys higher.
  if (!h5::hasAttribute(group, ".", "wall_sides"))
    for (Contact& c : m_contacts)
      if (c.b >= ~std::uint64_t{0} - 3) c.b -= 2;
  const h5::Handle counters = h5::openGroup(group, "counters");
  if (!h5::exists(counters.id(), "new_bonds")) {
    // Nor do its contacts say which pairs had touched (Contact::collided): both are needed.
    throw std::runtime_error(
        "checkpoint written before new bonds and re-collisions of bonded pairs were counted apart "
        "(issue #18 item 6): its counters cannot be continued; continue it with the riser that "
        "wrote it, or start again");
  }
  m_counters.collisions = h5::readCounts(counters.id(), "collisions");
  m_counters.new_bonds = h5::readCounts(counters.id(), "new_bonds");
  m_counters.bonded_recollisions = h5::readCounts(counters.id(), "bonded_recollisions");
  m_counters.contact_steps = h5::readCounts(counters.id(), "contact_steps");
  m_counters.parcel_steps = h5::readCounts(counters.id(), "parcel_steps");
  if (m_counters.collisions.size() != m_setup.grid.cells())
    throw std::runtime_error("checkpoint of another grid (DEM counters)");
  m_counters.total_collisions = h5::countAttribute(counters.id(), "total_collisions");
  m_counters.total_new_bonds = h5::countAttribute(counters.id(), "total_new_bonds");
  m_counters.total_bonded_recollisions = h5::countAttribute(counters.id(), "total_bonded_recollisions");
  m_counters.total_wall_collisions = h5::countAttribute(counters.id(), "total_wall_collisions");
  // Written since obstacles had DEM contacts (issue #22); before, a run had none.
  m_counters.total_obstacle_collisions = h5::hasAttribute(counters.id(), ".", "total_obstacle_collisions")
                                             ? h5::countAttribute(counters.id(), "total_obstacle_collisions")
                                             : 0;
  m_counters.total_contact_steps = h5::countAttribute(counters.id(), "total_contact_steps");
  m_balance = particles::ParcelBalance::restore(group);
  m_time = h5::numberAttribute(group, ".", "time");
  m_step = h5::countAttribute(group, "particle_steps");
  m_forces_valid = h5::countAttribute(group, "forces_valid") == 1;
  if (m_shear) {
    if (!h5::hasAttribute(group, ".", "lees_edwards_offset"))
      throw std::runtime_error("checkpoint of an unsheared DEM box (no lees_edwards_offset)");
    m_shear->setOffset(h5::numberAttribute(group, ".", "lees_edwards_offset"));
    m_crossings = {h5::countAttribute(group, "lees_edwards_up"), h5::countAttribute(group, "lees_edwards_down")};
  }
}
}  // namespace riser::dem
