#include "dsmc/DsmcPhase.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "core/Config.hpp"
#include "core/Hdf5.hpp"

namespace riser::dsmc {
namespace h5 = core::h5;

DsmcPhase::DsmcPhase(DsmcStepSetup setup, const agglomeration::TrackingParams& tracking)
    : m_step(std::move(setup)) {
  if (tracking.enabled) {
    m_tracker = std::make_unique<agglomeration::AgglomerateTracker>();
    m_step.track(m_tracker.get(), tracking);
  }
  m_step.placeInitial();
}

particles::CollisionCounts DsmcPhase::counters() const {
  const CollisionCounters& c = m_step.collisions().counters();
  return {c.collisions,          c.sticking,        c.new_bonds,
          c.bonded_recollisions, c.parcel_steps,    c.total_collisions,
          c.total_sticking,      c.total_new_bonds, c.total_bonded_recollisions,
          m_tracker != nullptr, m_step.obstacleContacts()};
}

std::vector<std::int64_t> DsmcPhase::agglomerateLabels() const {
  const auto ids = m_step.parcels().id();
  std::vector<std::int64_t> labels(ids.size(), -1);
  if (!m_tracker) return labels;
  for (std::size_t k = 0; k < ids.size(); ++k)
    labels[k] = m_tracker->agglomerateId(static_cast<agglomeration::ParcelId>(ids[k]));
  return labels;
}

std::vector<std::pair<std::string, double>> DsmcPhase::stageTimes() const {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [name, seconds] : m_step.stageTimes().named()) out.emplace_back(name, seconds);
  return out;
}

void DsmcPhase::save(hid_t group) const {
  m_step.save(group);
  if (m_tracker) m_tracker->save(h5::group(group, "bonds").id());
}

void DsmcPhase::restore(hid_t group) {
  // save() writes bonds/ exactly when tracking is on. The run's datasets, fixed at its start,
  // count new bonds and re-collisions of bonded pairs only with tracking, so it must not change.
  const bool tracked = h5::exists(group, "bonds");
  if (tracked != (m_tracker != nullptr)) {
    throw core::ConfigError(
        fmt::format("agglomeration.tracking.enabled: the checkpoint was written with it {}, the "
                    "configuration says {}; a restart must keep it (the run's outputs count new "
                    "bonds only where bonds are tracked)",
                    tracked, m_tracker != nullptr));
  }
  m_step.restore(group);
  if (m_tracker) m_tracker->restore(h5::openGroup(group, "bonds").id());
}

}  // namespace riser::dsmc
