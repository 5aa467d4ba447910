#include "gas/KfixGasPhase.hpp"

#include "core/Hdf5.hpp"

namespace riser::gas {

void KfixGasPhase::cellVelocity(std::span<double> ux, std::span<double> uy) const {
  m_solver.cellVelocityX(ux);
  m_solver.cellVelocityY(uy);
}

std::string KfixGasPhase::setupNote() const {
  const ImmersedBoundary& ib = m_solver.immersedBoundary();
  std::string note = "pressure solver " + m_solver.pressureSolverName() + " (" + m_solver.pressureSolverReason() + ")";
  if (!ib.empty()) {
    note += "; " + std::to_string(ib.obstacles()) + " obstacle(s): " +
            std::to_string(ib.u().solid.size() + ib.v().solid.size()) + " solid faces, " +
            std::to_string(ib.u().cut.size() + ib.v().cut.size()) + " faces at the surface";
  }
  return note;
}

void KfixGasPhase::save(hid_t group) const {
  core::h5::writeArray(group, "u", m_solver.u(), {m_solver.u().size()}, "m/s");
  core::h5::writeArray(group, "v", m_solver.v(), {m_solver.v().size()}, "m/s");
  core::h5::writeArray(group, "p", m_solver.pressure(), {m_solver.pressure().size()}, "Pa");
  m_convergence.save(group);
}

void KfixGasPhase::restore(hid_t group, double time, long steps) {
  m_solver.setState(core::h5::readArray(group, "u").data, core::h5::readArray(group, "v").data,
                    core::h5::readArray(group, "p").data);
  m_solver.setClock(time, steps);
  m_convergence.restore(group);
}

std::unique_ptr<GasPhase> KfixGasPhase::make(const core::Grid& grid, const core::Boundaries& b,
                                             const GasParams& p) {
  return std::make_unique<KfixGasPhase>(grid, b, p);
}

}  // namespace riser::gas
