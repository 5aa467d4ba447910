#include "app/DsmcParticles.hpp"

#include "app/Case.hpp"

namespace riser::app {
namespace {

/// The particle phase of a case; takes the case's drag law and collision scheme.
dsmc::ParticlePhaseSetup particleSetup(Case& c) {
  dsmc::ParticlePhaseSetup s;
  s.grid = c.grid;
  s.sides = c.boundaries;
  s.particles = c.particles;
  s.collision = c.collision;
  s.drag = std::move(c.drag);
  s.scheme = std::move(c.scheme);
  s.rule = c.rule.get();
  s.cohesion = c.cohesion.force_law.get();
  s.gravity = Eigen::Vector2d(0.0, -c.gas.gravity);
  s.seed = c.run.seed;
  return s;
}

}  // namespace

DsmcParticles::DsmcParticles(Case& c) : m_phase(particleSetup(c)) {
  if (c.tracking.enabled) {
    m_tracker = std::make_unique<agglomeration::AgglomerateTracker>();
    m_phase.track(m_tracker.get(), c.tracking);
  }
  m_phase.placeInitial();
}

CollisionCounts DsmcParticles::counters() const {
  const dsmc::CollisionCounters& c = m_phase.collisions().counters();
  return {c.collisions, c.agglomerating, c.parcel_steps, c.total_collisions, c.total_agglomerating};
}

std::vector<std::int64_t> DsmcParticles::agglomerateLabels() const {
  const auto ids = m_phase.parcels().id();
  std::vector<std::int64_t> labels(ids.size(), -1);
  if (!m_tracker) return labels;
  for (std::size_t k = 0; k < ids.size(); ++k)
    labels[k] = m_tracker->agglomerateId(static_cast<agglomeration::ParcelId>(ids[k]));
  return labels;
}

}  // namespace riser::app
