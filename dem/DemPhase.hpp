#pragma once
/// \file The soft-sphere DEM particle path (`collision: {model: dem}`) as an
/// particles::ParticlePhase: dem::DemStep (contacts, walls, open sides) plus what the run adds
/// around it, so the same input runs either way:
///   - drag from the configured drag law, F = D (u_g - v) - V_p grad p (seed 000 Eq. 6),
///     evaluated before every DEM step and held over it (DemStep::externalForceX/Y), and
///     the same drag, summed per gas cell, handed back to the gas (seed 000 Eq. 3);
///   - injection at the inlet from particles.inlet (real particles, weight 1);
///   - counters, balance and agglomerates (connected components of cohesive contacts) in
///     the shapes the run output expects.
/// Explicit drag over a DEM step needs dt < tau_p = m/D; DEM steps are a fraction of a
/// contact time, far below tau_p for any riser particle, and a violation is an error.
/// Checkpoints hold the DEM step's state (DemStep::save) and the inlet's deferred count.

#include <memory>
#include <vector>

#include "dem/DemStep.hpp"
#include "particles/GasSampler.hpp"
#include "particles/ParticleMotion.hpp"
#include "particles/Porosity.hpp"
#include "particles/ParticleParams.hpp"
#include "particles/ParticlePhase.hpp"
#include "particles/drag/DragLaw.hpp"

namespace riser::dem {

/// What a DemPhase is built from (named, so tests build one without YAML).
struct DemPhaseSetup {
  DemStepSetup step;                       ///< grid, sides, contact law, cohesion, gravity
  particles::ParticleParams particles;     ///< material and inlet
  std::unique_ptr<particles::DragLaw> drag;
  int subcells_x = 1, subcells_y = 1;      ///< of the sub-cell granular temperature diagnostic
  std::uint64_t seed = 1;                  ///< of the injection stream
};

class DemPhase final : public particles::ParticlePhase {
 public:
  explicit DemPhase(DemPhaseSetup setup);

  void advance(const gas::GasFieldView& gas, double dt_gas) override;
  void porosity(std::span<double> eps_g) const override;
  void interphaseCoupling(std::span<double> beta, std::span<double> s_x,
                          std::span<double> s_y) const override;
  const particles::Parcels& parcels() const override { return m_phase.parcels(); }
  const particles::ParcelBalance& balance() const override { return m_phase.balance(); }
  std::uint64_t stepIndex() const override { return m_phase.stepIndex(); }
  double kineticEnergy() const override;
  particles::CollisionCounts counters() const override;
  void resetCounters() override { m_phase.resetCounters(); }
  std::vector<std::int64_t> agglomerateLabels() const override;
  particles::Binning binning() const override { return m_binning; }
  std::vector<std::pair<std::string, double>> stageTimes() const override { return {}; }
  void save(hid_t group) const override;
  void restore(hid_t group) override;

  const dem::DemStep& phase() const { return m_phase; }
  /// Drag exchanged during the last advance() (sum of J over particles and steps, per cell).
  const particles::DragExchange& exchange() const { return m_exchange; }

 private:
  /// Sets the external force of every particle to its drag and pressure force in the
  /// frozen gas and adds the drag impulse over the next step of length dt to m_exchange.
  void setDrag(double dt);
  /// Adds the particles entering through the inlet during dt_gas.
  void inject(double dt_gas);
  /// True if a particle of diameter d at (x, y, z) overlaps none of `near` (indices) nor a wall.
  bool freeSpot(double x, double y, double z, double d, const std::vector<std::size_t>& near) const;

  core::Grid m_grid;
  core::Boundaries m_sides;
  particles::ParticleParams m_params;
  std::unique_ptr<particles::DragLaw> m_drag;
  dem::DemStep m_phase;
  particles::Binning m_binning;
  particles::GasSampler m_sampler;
  particles::DragExchange m_exchange;
  std::vector<double> m_coef;  ///< D of each particle in the current step, kg/s
  mutable particles::PorosityScratch m_porosity_cells;  ///< scratch of porosity()
  mutable std::vector<std::uint64_t> m_sticking;  ///< scratch of counters(): new bonds + bonded re-collisions
  std::uint64_t m_seed = 1;
  std::uint64_t m_gas_step = 0;   ///< key of the injection stream
  std::uint64_t m_deferred = 0;   ///< inlet particles that found no free spot yet
};

}  // namespace riser::dem
