#pragma once
/// \file The DSMC particle path (`collision.model: dsmc | none`): dsmc::ParticlePhase with
/// the optional agglomerate tracker, as an app::ParticleSolver.

#include <memory>

#include "agglomeration/AgglomerateTracker.hpp"
#include "app/ParticleSolver.hpp"
#include "dsmc/ParticlePhase.hpp"

namespace riser::app {

class DsmcParticles final : public ParticleSolver {
 public:
  /// Takes the case's drag law and collision scheme; places particles.initial.
  explicit DsmcParticles(Case& c);

  void advance(const gas::GasFieldView& gas, double dt_gas) override { m_phase.advance(gas, dt_gas); }
  void porosity(std::span<double> eps_g) const override { m_phase.porosity(eps_g); }
  void interphaseCoupling(std::span<double> beta, std::span<double> s_x, std::span<double> s_y,
                          bool implicit) const override {
    m_phase.interphaseCoupling(beta, s_x, s_y, implicit);
  }
  const dsmc::Parcels& parcels() const override { return m_phase.parcels(); }
  const dsmc::ParcelBalance& balance() const override { return m_phase.balance(); }
  std::uint64_t stepIndex() const override { return m_phase.stepIndex(); }
  double kineticEnergy() const override { return m_phase.kineticEnergy(); }
  CollisionCounts counters() const override;
  void resetCounters() override { m_phase.collisions().resetCounters(); }
  std::vector<std::int64_t> agglomerateLabels() const override;
  dsmc::Binning binning() const override { return m_phase.collisions().binning(); }
  dsmc::ParticlePhase* dsmcPhase() override { return &m_phase; }
  const dsmc::ParticlePhase* dsmcPhase() const override { return &m_phase; }
  agglomeration::AgglomerateTracker* tracker() override { return m_tracker.get(); }
  const agglomeration::AgglomerateTracker* tracker() const override { return m_tracker.get(); }

 private:
  dsmc::ParticlePhase m_phase;
  std::unique_ptr<agglomeration::AgglomerateTracker> m_tracker;  ///< bonds of agglomerating collisions
};

}  // namespace riser::app
